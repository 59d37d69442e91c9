# Installs the build into PREFIX and runs the package from there, outside the build tree.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE installed OUTPUT_QUIET)
if (NOT installed EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${installed}")
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PREFIX}/${PACKAGE_DIR}"
          "${PYTHON}" -c "import mocap, mocap.numpy, sys; r = mocap.vtkMocapReader(); r.SetFileName(sys.argv[1]); r.Update(); print(mocap.__file__, r.GetOutput().GetNumberOfPoints())"
          "${DATA}/cmu-bvh/07/07_01.bvh"
  RESULT_VARIABLE ran OUTPUT_VARIABLE printed ERROR_VARIABLE errors)
message(STATUS "${printed}${errors}")
if (NOT ran EQUAL 0 OR NOT printed MATCHES "^${PREFIX}/.*mocap/__init__.py 12046")
  message(FATAL_ERROR "the installed package did not run from ${PREFIX}")
endif ()
execute_process(COMMAND "${PREFIX}/bin/mocap" --version RESULT_VARIABLE version OUTPUT_QUIET)
if (NOT version EQUAL 0)
  message(FATAL_ERROR "the installed mocap does not run")
endif ()
