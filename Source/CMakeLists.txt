# The VTK-independent core: readers, kinematics, features, segmentation, index and queries.
add_library(MocapCore
  Core/AtomicOutput.cxx
  Core/Diagnostics.cxx
  Core/FileText.cxx
  Core/ForwardKinematics.cxx
  Core/InputLimitParameters.cxx
  Core/InputLimits.cxx
  Core/Motion.cxx
  Core/Parallel.cxx
  Core/JointNames.cxx
  Core/MappedFile.cxx
  Core/ParameterRange.cxx
  Core/ParameterTable.cxx
  Core/RoleInference.cxx
  Core/Roles.cxx
  Core/Skeleton.cxx
  Core/Suggestions.cxx
  Core/TextCursor.cxx
  Evaluation/ClipLabels.cxx
  Evaluation/Evaluation.cxx
  Evaluation/NamePattern.cxx
  Evaluation/RetrievalScores.cxx
  Features/BodyMeasures.cxx
  Features/FeatureTrace.cxx
  Features/FeatureSelection.cxx
  Features/FeatureSelectionParameters.cxx
  Features/FeatureTable.cxx
  Features/Primitives.cxx
  Features/RelationalFeatures.cxx
  Features/TermEvaluator.cxx
  Index/DocumentTable.cxx
  Index/IndexBuilder.cxx
  Index/IndexFile.cxx
  Index/IndexFormat.cxx
  Index/IndexGroupCheck.cxx
  Index/IndexSerialize.cxx
  Index/IndexLock.cxx
  Index/IndexStorage.cxx
  Index/IndexWriter.cxx
  Index/InvertedIndex.cxx
  Index/MotionDatabase.cxx
  Index/RecordingStamp.cxx
  Query/AutomaticFeatures.cxx
  Query/HitRanking.cxx
  Query/HitSearch.cxx
  Query/MotionTemplate.cxx
  Query/QueryParameters.cxx
  Query/PoseDtw.cxx
  Query/QueryByExample.cxx
  Query/RunDtw.cxx
  Query/ScoreCalibration.cxx
  Query/SegmentQuery.cxx
  Query/TraceDtw.cxx
  Readers/AmcReader.cxx
  Readers/AsfReader.cxx
  Readers/BvhReader.cxx
  Readers/IsolatedRead.cxx
  Readers/MotionLoader.cxx
  Readers/ReadParameters.cxx
  Readers/SceneFiles.cxx
  Readers/SceneFileSystem.cxx
  Readers/SceneReader.cxx
  Segmentation/Segment.cxx
  )
add_library(Mocap::Core ALIAS MocapCore)
target_include_directories(MocapCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mocap>")
set_target_properties(MocapCore PROPERTIES EXPORT_NAME Core)
find_package(Threads REQUIRED)
target_link_libraries(MocapCore PUBLIC Eigen3::Eigen PRIVATE Threads::Threads assimp::assimp)
target_compile_features(MocapCore PUBLIC cxx_std_17)
# Square roots need not set errno and floating-point operations raise no traps the core would
# catch: without either assumption GCC keeps a branch in each loop over frames that takes a square
# root or divides by a selected value, and does not vectorize it. Neither flag changes a result
# (no reassociation; FeatureDigestTest holds the bits); the core reads errno only after system
# calls. No contraction into fused multiply-adds, which GCC does by default in C++ wherever the
# target has them: the AVX-512 clones of the loops (Core/VectorClones.h) would round otherwise.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(MocapCore PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
endif()
# Installed as Mocap::Core of the CMake package (MocapConfig.cmake), headers as they lie here.
install(TARGETS MocapCore EXPORT MocapTargets LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mocap"
  FILES_MATCHING PATTERN "*.h")
