# The command layer as a library, so tests can call commands' helpers directly.
add_library(MocapApps STATIC
  Common/ChangedRecordings.cxx
  Common/CheckedFileBuffer.cxx
  Common/Command.cxx
  Common/Csv.cxx
  Common/PrintableText.cxx
  Common/FeatureOptions.cxx
  Common/Json.cxx
  Common/MotionBatch.cxx
  Common/MotionInput.cxx
  Common/AnimationOutput.cxx
  Common/ImageOutput.cxx
  Common/OutputFile.cxx
  Common/OutputSafety.cxx
  Common/ExampleCut.cxx
  Common/ExampleQuery.cxx
  Common/QueryArguments.cxx
  Common/QueryPipeline.cxx
  Common/ScratchOutput.cxx
  Common/VtkPipeline.cxx
  Commands/BenchCommand.cxx
  Commands/CommandList.cxx
  Commands/FeatureCsvCommand.cxx
  Commands/EvalCommand.cxx
  Commands/ExportCommand.cxx
  Commands/FeaturesCommand.cxx
  Commands/GalleryCommand.cxx
  Commands/IndexCommand.cxx
  Commands/InfoCommand.cxx
  Benchmarks/GrowthBenchmark.cxx
  Benchmarks/MemoryBenchmark.cxx
  Commands/PlotCommand.cxx
  Benchmarks/QueryBenchmark.cxx
  Benchmarks/RetrievalBenchmark.cxx
  Commands/QueryCommand.cxx
  Commands/SegmentCommand.cxx
  Commands/TemplateCommand.cxx
  Commands/ViewCommand.cxx
  )
set_target_properties(MocapApps PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(MocapApps PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapApps PUBLIC Mocap::Core Mocap::Filters Mocap::Rendering Boost::program_options
  PRIVATE VTK::FiltersCore VTK::IOImage VTK::IOMovie VTK::IOOggTheora VTK::RenderingCore)
# The shared data is the default corpus of a mocap run from this build's bin folder only; an installed
# mocap reads the folder MOCAP_DATA_DIR names in its environment (DefaultDataDirectory).
target_compile_definitions(MocapApps PRIVATE MOCAP_DEFAULT_DATA_DIR="${MOCAP_DATA_DIR}"
  MOCAP_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

add_executable(mocap mocap.cxx)
target_link_libraries(mocap PRIVATE MocapApps)
target_compile_definitions(mocap PRIVATE MOCAP_VERSION="${PROJECT_VERSION}")
install(TARGETS mocap)
