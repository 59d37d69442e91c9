cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK config looks for MPI's C part.
project(mocap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
# Installed binaries, libraries and the Python module find each other relative to themselves:
# bin/ -> lib/, lib/ -> lib/, lib/python3/dist-packages/mocap/ -> lib/.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib;$ORIGIN;$ORIGIN/../../..")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

include(CTest)

# MOCAP_CORE_ONLY builds the VTK-independent core and its GoogleTest suite alone: the sanitizer
# build (.ci/sanitize) and the fuzz targets (MOCAP_FUZZ, Testing/Fuzz) need nothing else.
option(MOCAP_CORE_ONLY "Build only Source/ and its unit tests (no VTK, no command line)" OFF)
option(MOCAP_FUZZ "Build the libFuzzer targets of Testing/Fuzz (needs clang)" OFF)
set(MOCAP_SANITIZE "" CACHE STRING
  "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty: none")
if (MOCAP_SANITIZE)
  add_compile_options(-fsanitize=${MOCAP_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MOCAP_SANITIZE})
endif ()

# Real recordings used by tests and benchmarks, read in place (never copied into the tree).
set(MOCAP_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared real motion data (see its README)")
get_filename_component(MOCAP_DATA_DIR "${MOCAP_DATA_DIR}" ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# FBX, glTF and Collada input (Debian's libassimp-dev); BVH and ASF/AMC keep our own readers.
find_package(assimp 5.2 REQUIRED)
if (MOCAP_CORE_ONLY OR MOCAP_FUZZ)
  if (MOCAP_FUZZ)
    # Coverage instrumentation for libFuzzer in the core; static so the targets stand alone.
    add_compile_options(-fsanitize=fuzzer-no-link)
    set(BUILD_SHARED_LIBS OFF)
  endif ()
  add_subdirectory(Source)
  if (BUILD_TESTING AND NOT MOCAP_FUZZ)
    find_package(GTest REQUIRED)
    add_subdirectory(Testing/Core)
  endif ()
  if (MOCAP_FUZZ)
    add_subdirectory(Testing/Fuzz)
  endif ()
  return()
endif ()

find_package(Boost REQUIRED COMPONENTS program_options)
find_package(GTest REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  ChartsCore
  CommonColor
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMisc
  FiltersCore
  FiltersSources
  InteractionStyle
  InteractionWidgets
  IOExportGL2PS
  IOImage
  IOMovie
  IOOggTheora
  RenderingAnnotation
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingGL2PSOpenGL2
  RenderingOpenGL2
  TestingCore
  TestingRendering
  ViewsContext2D
  WrappingPythonCore
  Python)

# Python that carries Debian's VTK bindings (python3-vtk9).
set(MOCAP_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python with VTK 9.1 bindings")
set(MOCAP_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

add_subdirectory(Source)

# Baseline images are plain PNGs in Data/Baseline, found through ExternalData's DATA{} paths.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(ExternalData_BINARY_ROOT "${CMAKE_BINARY_DIR}/ExternalData")

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Rendering/vtk.module"
  REQUEST_MODULES   Mocap::Filters Mocap::Rendering
  PROVIDES_MODULES  mocap_modules
  ENABLE_TESTS      "${BUILD_TESTING}")
# The CMake package: find_package(Mocap) gives Mocap::Core, Mocap::Filters (the data module) and
# Mocap::Rendering, headers in include/mocap (Testing/Consumer builds against an installed prefix).
set(MOCAP_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Mocap")
vtk_module_build(
  MODULES               ${mocap_modules}
  PACKAGE               Mocap
  INSTALL_HEADERS       ON
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/mocap"
  INSTALL_EXPORT        MocapTargets
  CMAKE_DESTINATION     "${MOCAP_CMAKE_DESTINATION}"
  TEST_DIRECTORY_NAME   "../Testing"
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
if (BUILD_TESTING)
  ExternalData_add_target(mocap-data)
endif ()
vtk_module_wrap_python(
  MODULES             ${mocap_modules}
  TARGET              Mocap::FiltersPython
  WRAPPED_MODULES     mocap_wrapped_modules
  PYTHON_PACKAGE      "mocap"
  MODULE_DESTINATION  "${MOCAP_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/__init__.py.in"
  "${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocap/__init__.py" COPYONLY)
# The package's pure-Python modules: conveniences that raise, and numpy arrays of the outputs.
foreach (module IN ITEMS pipeline numpy)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/${module}.py"
    "${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocap/${module}.py" COPYONLY)
endforeach ()
install(FILES "${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocap/__init__.py"
              "${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocap/pipeline.py"
              "${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocap/numpy.py"
  DESTINATION "${MOCAP_PYTHON_DESTINATION}/mocap")

include(CMakePackageConfigHelpers)
configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/MocapConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${MOCAP_CMAKE_DESTINATION}/MocapConfig.cmake"
  INSTALL_DESTINATION "${MOCAP_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${MOCAP_CMAKE_DESTINATION}/MocapConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/${MOCAP_CMAKE_DESTINATION}/MocapConfig.cmake"
              "${CMAKE_BINARY_DIR}/${MOCAP_CMAKE_DESTINATION}/MocapConfigVersion.cmake"
  DESTINATION "${MOCAP_CMAKE_DESTINATION}")

add_subdirectory(Apps)
