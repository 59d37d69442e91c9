# GoogleTest suites for the VTK-independent core, reading ../shared/data in place.
add_library(MocapTestSupport STATIC TestData.cxx ColladaWriter.cxx)
target_link_libraries(MocapTestSupport PUBLIC Mocap::Core GTest::gtest)
target_include_directories(MocapTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(MocapTestSupport PRIVATE MOCAP_DATA_DIR="${MOCAP_DATA_DIR}")

add_executable(MocapCoreTests
  SegmentTest.cxx
  AtomicOutputTest.cxx
  AutomaticFeaturesTest.cxx
  MotionTemplateTest.cxx
  FeaturePrimitivesTest.cxx
  FeatureDigestTest.cxx
  FeatureTableTest.cxx
  HitSearchTest.cxx
  ParallelTest.cxx
  PoseDtwTest.cxx
  IndexFileTest.cxx
  IndexWriterTest.cxx
  IndexIntegrityTest.cxx
  IndexUpdateTest.cxx
  RelationalFeaturesTest.cxx
  QueryByExampleTest.cxx
  HitRankingTest.cxx
  RetrievalTest.cxx
  RunDtwTest.cxx
  AsfAmcReaderTest.cxx
  BvhReaderTest.cxx
  CorpusTest.cxx
  CrossFormatTest.cxx
  EvaluationTest.cxx
  NamePatternTest.cxx
  FkrefTest.cxx
  FuzzRegressionTest.cxx
  ../Fuzz/FuzzChecks.cxx
  MalformedInputTest.cxx
  RoleInferenceTest.cxx
  SceneReaderTest.cxx
  RolesTest.cxx
  SineCosineTest.cxx
  SkeletonFinderTest.cxx
  SuggestionsTest.cxx
  TextCursorTest.cxx
  )
target_link_libraries(MocapCoreTests PRIVATE MocapTestSupport GTest::gtest_main)
target_compile_definitions(MocapCoreTests PRIVATE MOCAP_DATA_DIR="${MOCAP_DATA_DIR}"
  MOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(MocapCoreTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Fuzz")
include(GoogleTest)
gtest_discover_tests(MocapCoreTests DISCOVERY_TIMEOUT 60)
