# The `mocap` executable run as a user runs it, its output compared with reference data.
add_executable(MocapAppsTests MocapBenchTest.cxx MocapClipsTest.cxx MocapEvalTest.cxx MocapInfoTest.cxx MocapExportTest.cxx MocapOneQueryTest.cxx MocapParametersTest.cxx MocapFeaturesTest.cxx MocapHostileInputTest.cxx MocapQueryTest.cxx MocapGalleryTest.cxx MocapIndexTest.cxx MocapTemplateTest.cxx MocapLibrariesTest.cxx MocapWritersAndScenesTest.cxx MocapRigsTest.cxx RunMocap.cxx)
target_link_libraries(MocapAppsTests PRIVATE MocapDrawings MocapApps MocapTestSupport GTest::gtest_main)
target_compile_definitions(MocapAppsTests PRIVATE
  MOCAP_DATA_DIR="${MOCAP_DATA_DIR}"
  MOCAP_EXECUTABLE="$<TARGET_FILE:mocap>"
  MOCAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(MocapAppsTests mocap mocap-draw)
include(GoogleTest)
# Several commands render (plot, render, gallery, eval --plot): they take turns on the X server
# with the other rendering tests (Testing/CMakeLists.txt).
gtest_discover_tests(MocapAppsTests DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK xserver)
