# libFuzzer targets for every parser and the index loader (Documentation/Reliability.md).
# Configured by Testing/Fuzz/run-fuzzers with clang, -DMOCAP_FUZZ=ON and
# -DMOCAP_SANITIZE=address,undefined; the core is then compiled with -fsanitize=fuzzer-no-link.
add_library(MocapFuzzChecks STATIC FuzzChecks.cxx)
target_link_libraries(MocapFuzzChecks PUBLIC Mocap::Core)
foreach (format IN ITEMS Asf Amc Bvh Index Scene SceneInProcess Template NamePattern)
  add_executable(Fuzz${format} FuzzMain.cxx)
  target_compile_definitions(Fuzz${format} PRIVATE MOCAP_FUZZ_CHECK=Check${format})
  target_link_libraries(Fuzz${format} PRIVATE MocapFuzzChecks)
  target_link_options(Fuzz${format} PRIVATE -fsanitize=fuzzer)
endforeach ()
# Writes seed indexes (real index files of hand-made segmentations) for FuzzIndex's corpus.
add_executable(MakeIndexSeeds MakeIndexSeeds.cxx)
target_link_libraries(MakeIndexSeeds PRIVATE MocapFuzzChecks)
