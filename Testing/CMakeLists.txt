# The Mocap::Filters module's test folder (vtk_module_build's TEST_DIRECTORY_NAME "../Testing"),
# which tests Mocap::Rendering too (a test dependency; Filters/Rendering/../Testing does not exist).
# VTK-driver tests (TestX.cxx) must sit in this folder; GoogleTest suites live in subfolders.
vtk_add_test_cxx(MocapFiltersCxxTests tests
  NO_DATA NO_VALID
  TestMocapFeatureFilter.cxx
  TestMocapHitSequences.cxx
  TestMocapQueryFilter.cxx
  TestMocapReader.cxx
  TestMocapPolyData.cxx
  )
vtk_test_cxx_executable(MocapFiltersCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
target_compile_definitions(MocapFiltersCxxTests PRIVATE MOCAP_DATA_DIR="${MOCAP_DATA_DIR}")

# Image tests: rendered offscreen (under xvfb-run) and compared with Data/Baseline/<Test>.png.
vtk_add_test_cxx(MocapFiltersRenderingCxxTests renderingTests
  NO_DATA
  TestMocapGrowthPlot.cxx
  TestMocapHitGallery.cxx
  TestMocapHitGalleryAnimation.cxx
  TestMocapMotionViewer.cxx
  TestMocapPrecisionRecallPlot.cxx
  TestMocapSegmentPlot.cxx
  TestMocapTemplateHeatMap.cxx
  TestMocapTrajectoryView.cxx
  )
# Rendered, checked by its properties rather than an image.
vtk_add_test_cxx(MocapFiltersRenderingCxxTests renderingTests
  NO_DATA NO_VALID
  TestMocapMixedRigs.cxx
  TestMocapTimeSteps.cxx
  )
vtk_test_cxx_executable(MocapFiltersRenderingCxxTests renderingTests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
# Tests that render share one Xvfb server under `ctest -j2`; Mesa has crashed creating a context
# while another test rendered, so they take turns (RESOURCE_LOCK xserver).
foreach (test IN ITEMS TestMocapGrowthPlot TestMocapHitGallery TestMocapHitGalleryAnimation
    TestMocapMixedRigs TestMocapMotionViewer
    TestMocapPrecisionRecallPlot
    TestMocapSegmentPlot TestMocapTimeSteps TestMocapTrajectoryView)
  set_tests_properties(Mocap::FiltersCxx-${test} PROPERTIES RESOURCE_LOCK xserver)
endforeach ()
target_compile_definitions(MocapFiltersRenderingCxxTests PRIVATE
  MOCAP_DATA_DIR="${MOCAP_DATA_DIR}")

# Python: the wrapped package imported from the build tree with Debian's python3-vtk9.
foreach (script IN ITEMS TestMocapNumpy TestMocapPython TestMocapRigs)
  add_test(NAME Mocap::FiltersPython-${script}
    COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}.py"
            "${MOCAP_DATA_DIR}")
  set_tests_properties(Mocap::FiltersPython-${script} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: "
    RESOURCE_LOCK xserver)
endforeach ()

# The tree's layers (README.md, "Layers") and its formatting (.clang-format).
add_test(NAME Mocap::Style-Layers
  COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py"
          "${CMAKE_SOURCE_DIR}")
find_program(MOCAP_CLANG_FORMAT NAMES clang-format clang-format-14)
if (MOCAP_CLANG_FORMAT)
  add_test(NAME Mocap::Style-ClangFormat
    COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_format.py"
            "${CMAKE_SOURCE_DIR}" "${MOCAP_CLANG_FORMAT}")
endif ()

# mocap.query and `mocap query` give the same hits (TestMocapOneQuery.py).
add_test(NAME Mocap::FiltersPython-TestMocapOneQuery
  COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMocapOneQuery.py"
          "${MOCAP_DATA_DIR}" "$<TARGET_FILE:mocap>" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Mocap::FiltersPython-TestMocapOneQuery PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ")

# Every filter page states what a new instance holds, and every property is on a page.
add_test(NAME Mocap::FiltersPython-TestMocapFilterPages
  COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMocapFilterPages.py"
          "${CMAKE_SOURCE_DIR}")
set_tests_properties(Mocap::FiltersPython-TestMocapFilterPages PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ")

# Without an X display the rendering algorithms report an error instead of aborting.
add_test(NAME Mocap::FiltersPython-TestMocapNoDisplay
  COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMocapNoDisplay.py"
          "${MOCAP_DATA_DIR}")
set_tests_properties(Mocap::FiltersPython-TestMocapNoDisplay PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION};DISPLAY=")

# `cmake --install` into a scratch prefix, then the package imported and run from there.
add_test(NAME Mocap::FiltersPython-InstalledPackage
  COMMAND "${CMAKE_COMMAND}"
          "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
          "-DPREFIX=${CMAKE_BINARY_DIR}/Testing/Temporary/prefix"
          "-DPYTHON=${MOCAP_PYTHON_EXECUTABLE}"
          "-DPACKAGE_DIR=${MOCAP_PYTHON_DESTINATION}"
          "-DDATA=${MOCAP_DATA_DIR}"
          "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledPackage.cmake")

# The Python examples of Documentation/Examples, each checked against its baseline image.
foreach (example IN ITEMS trajectories_by_segment query_gallery segmentation_plot)
  add_test(NAME Mocap::FiltersPython-Example-${example}
    COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckExampleImage.py"
            "${CMAKE_SOURCE_DIR}/Documentation/Examples/${example}.py" "${MOCAP_DATA_DIR}"
            "${CMAKE_BINARY_DIR}/Testing/Temporary/Example-${example}.png"
            "${CMAKE_SOURCE_DIR}/Data/Baseline/Example-${example}.png")
  set_tests_properties(Mocap::FiltersPython-Example-${example} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}"
    RESOURCE_LOCK xserver)
endforeach ()

add_subdirectory(Core)
add_subdirectory(Apps)
add_subdirectory(Docs)
