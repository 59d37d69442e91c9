# GoogleTest suites for the VTK-independent core, reading ../shared/data in place.
add_executable(MocapCoreTests
  AsfAmcReaderTest.cxx
  BvhReaderTest.cxx
  CorpusTest.cxx
  CrossFormatTest.cxx
  FkrefTest.cxx
  MalformedInputTest.cxx
  RolesTest.cxx
  SkeletonFinderTest.cxx
  TextCursorTest.cxx
  TestData.cxx
  )
target_link_libraries(MocapCoreTests PRIVATE Mocap::Core GTest::gtest_main)
target_compile_definitions(MocapCoreTests PRIVATE MOCAP_DATA_DIR="${MOCAP_DATA_DIR}")
include(GoogleTest)
gtest_discover_tests(MocapCoreTests DISCOVERY_TIMEOUT 60)
