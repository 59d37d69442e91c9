# Installs the build into PREFIX and runs the package from there, outside the build tree: the
# Python package, the command line, and a C++ program built against the CMake package.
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

# The installed mocap hands what draws to the mocap-draw it installed (libexec/mocap).
execute_process(COMMAND "${PREFIX}/bin/mocap" gallery --help
  RESULT_VARIABLE drawing_ran OUTPUT_VARIABLE drawing_out ERROR_VARIABLE drawing_err)
if (NOT drawing_ran EQUAL 0 OR NOT drawing_out MATCHES "Usage: mocap gallery")
  message(FATAL_ERROR "the installed mocap did not hand gallery to mocap-draw:\n${drawing_err}")
endif ()

# The build machine's data folder is no default of an installed mocap; MOCAP_DATA_DIR names one.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=MOCAP_DATA_DIR "${PREFIX}/bin/mocap" info
  RESULT_VARIABLE unset_ran OUTPUT_VARIABLE unset_out ERROR_VARIABLE unset_err)
string(FIND "${unset_out}${unset_err}" "${DATA}" unset_at)
if (NOT unset_at EQUAL -1)
  message(FATAL_ERROR "the installed mocap read the build's data folder ${DATA}:\n${unset_err}")
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "MOCAP_DATA_DIR=${DATA}/cmu-bvh/07" "${PREFIX}/bin/mocap" info
  RESULT_VARIABLE named_ran OUTPUT_VARIABLE named_out ERROR_VARIABLE named_err)
string(FIND "${named_out}" "${DATA}/cmu-bvh/07/07_01.bvh" named_at)
if (NOT named_ran EQUAL 0 OR named_at EQUAL -1)
  message(FATAL_ERROR "MOCAP_DATA_DIR=${DATA}/cmu-bvh/07 mocap info did not read it:\n${named_err}")
endif ()

# A C++ consumer configured and built out of tree against the prefix, then run.
set(consumer "${PREFIX}-consumer")
file(REMOVE_RECURSE "${consumer}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Testing/Consumer" -B "${consumer}"
  "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE configured OUTPUT_VARIABLE log ERROR_VARIABLE log)
if (NOT configured EQUAL 0)
  message(FATAL_ERROR "find_package(Mocap) from ${PREFIX} failed:\n${log}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${consumer}"
  RESULT_VARIABLE built OUTPUT_VARIABLE log ERROR_VARIABLE log)
if (NOT built EQUAL 0)
  message(FATAL_ERROR "the consumer did not build against ${PREFIX}:\n${log}")
endif ()
execute_process(COMMAND "${consumer}/consumer" "${DATA}/cmu-bvh/07/07_01.bvh"
  RESULT_VARIABLE ran OUTPUT_VARIABLE printed ERROR_VARIABLE errors)
message(STATUS "consumer: ${printed}${errors}")
if (NOT ran EQUAL 0 OR NOT printed STREQUAL "317 frames, 38 joints; 12046 points\n")
  message(FATAL_ERROR "the consumer built against ${PREFIX} did not read the walk")
endif ()
# Headless: nothing the program loads draws (no X11, OpenGL or VTK rendering library).
execute_process(COMMAND ldd "${consumer}/consumer" OUTPUT_VARIABLE loaded RESULT_VARIABLE listed)
if (NOT listed EQUAL 0 OR NOT loaded MATCHES "libMocapFilters" OR
    loaded MATCHES "libX11|libGL|libvtkRendering|libMocapRendering")
  message(FATAL_ERROR "the data module's consumer loads rendering libraries:\n${loaded}")
endif ()
file(REMOVE_RECURSE "${consumer}")
