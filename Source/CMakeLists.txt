# The VTK-independent core: readers, kinematics (and later features, segmentation, index, query).
add_library(MocapCore
  Core/Diagnostics.cxx
  Core/FileText.cxx
  Core/ForwardKinematics.cxx
  Core/Motion.cxx
  Core/Roles.cxx
  Core/Skeleton.cxx
  Core/TextCursor.cxx
  Features/BodyMeasures.cxx
  Features/FeatureTable.cxx
  Features/Primitives.cxx
  Features/RelationalFeatures.cxx
  Index/InvertedIndex.cxx
  Query/HitSearch.cxx
  Query/SegmentQuery.cxx
  Readers/AmcReader.cxx
  Readers/AsfReader.cxx
  Readers/BvhReader.cxx
  Readers/MotionLoader.cxx
  Segmentation/AdaptiveSegmenter.cxx
  )
add_library(Mocap::Core ALIAS MocapCore)
target_include_directories(MocapCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapCore PUBLIC Eigen3::Eigen)
target_compile_features(MocapCore PUBLIC cxx_std_17)
