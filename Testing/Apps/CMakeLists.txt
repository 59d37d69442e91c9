# The `mocap` executable run as a user runs it, its output compared with reference data.
add_executable(MocapAppsTests MocapEvalTest.cxx MocapInfoTest.cxx MocapExportTest.cxx MocapFeaturesTest.cxx MocapQueryTest.cxx RunMocap.cxx)
target_link_libraries(MocapAppsTests PRIVATE MocapApps MocapTestSupport GTest::gtest_main)
target_compile_definitions(MocapAppsTests PRIVATE
  MOCAP_DATA_DIR="${MOCAP_DATA_DIR}"
  MOCAP_EXECUTABLE="$<TARGET_FILE:mocap>"
  MOCAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(MocapAppsTests mocap)
include(GoogleTest)
gtest_discover_tests(MocapAppsTests DISCOVERY_TIMEOUT 60)
