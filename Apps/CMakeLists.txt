# The command layer as libraries, so tests can call commands' helpers directly: what computes
# (MocapAppsCore, no VTK library: `mocap` links it alone and starts in milliseconds) and what
# draws (MocapApps: the drawing commands and the drawings of the others, Common/Drawings.h), which
# `mocap-draw` runs when `mocap` hands it a command line that draws.
add_library(MocapAppsCore STATIC
  Common/ChangedRecordings.cxx
  Common/CheckedFileBuffer.cxx
  Common/Command.cxx
  Common/Csv.cxx
  Common/PrintableText.cxx
  Common/Programs.cxx
  Common/FeatureOptions.cxx
  Common/Json.cxx
  Common/MotionBatch.cxx
  Common/MotionInput.cxx
  Common/OutputFile.cxx
  Common/OutputSafety.cxx
  Common/ExampleCut.cxx
  Common/ExampleQuery.cxx
  Common/QueryArguments.cxx
  Common/ScratchOutput.cxx
  Commands/BenchCommand.cxx
  Commands/CommandList.cxx
  Commands/FeatureCsvCommand.cxx
  Commands/EvalCommand.cxx
  Commands/ExportCommand.cxx
  Commands/FeaturesCommand.cxx
  Commands/IndexCommand.cxx
  Commands/InfoCommand.cxx
  Benchmarks/GrowthBenchmark.cxx
  Benchmarks/MemoryBenchmark.cxx
  Benchmarks/QueryBenchmark.cxx
  Benchmarks/RetrievalBenchmark.cxx
  Commands/QueryCommand.cxx
  Commands/SegmentCommand.cxx
  Commands/TemplateCommand.cxx
  )
set_target_properties(MocapAppsCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(MocapAppsCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapAppsCore PUBLIC Mocap::Core Boost::program_options)
# The shared data is the default corpus of a mocap run from this build's bin folder only; an installed
# mocap reads the folder MOCAP_DATA_DIR names in its environment (DefaultDataDirectory).
target_compile_definitions(MocapAppsCore PRIVATE MOCAP_DEFAULT_DATA_DIR="${MOCAP_DATA_DIR}"
  MOCAP_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

add_library(MocapApps STATIC
  Common/AnimationOutput.cxx
  Common/ImageOutput.cxx
  Common/QueryPipeline.cxx
  Common/VtkPipeline.cxx
  Commands/DrawingCommands.cxx
  Commands/GalleryCommand.cxx
  Commands/PlotCommand.cxx
  Commands/ViewCommand.cxx
  )
set_target_properties(MocapApps PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(MocapApps PUBLIC MocapAppsCore Mocap::Filters Mocap::Rendering
  PRIVATE VTK::FiltersCore VTK::IOImage VTK::IOMovie VTK::IOOggTheora VTK::RenderingCore)

# The drawings the computing commands call (Drawings.h): objects of their own, linked straight
# into what links MocapApps (a static MocapApps would come before the MocapAppsCore that calls
# them); `mocap` has NoDrawings.cxx instead.
add_library(MocapDrawings OBJECT Common/Drawings.cxx)
set_target_properties(MocapDrawings PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(MocapDrawings PUBLIC MocapApps)

add_executable(mocap mocap.cxx Common/NoDrawings.cxx)
target_link_libraries(mocap PRIVATE MocapAppsCore)
target_compile_definitions(mocap PRIVATE MOCAP_VERSION="${PROJECT_VERSION}")
install(TARGETS mocap)

add_executable(mocap-draw mocap.cxx)
target_link_libraries(mocap-draw PRIVATE MocapDrawings MocapApps)
target_compile_definitions(mocap-draw PRIVATE MOCAP_VERSION="${PROJECT_VERSION}" MOCAP_DRAWS)
# Two folders below the prefix: its libraries are $ORIGIN/../../lib.
set_target_properties(mocap-draw PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS mocap-draw RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/mocap")
