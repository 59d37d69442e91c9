# The documentation run as written: every command of README.md, UserGuide.md and each page of
# Documentation/Commands, a test per page, against the shared data (doc_commands.py); and the
# runner's own test, which shows it failing on broken examples.
file(GLOB command_pages RELATIVE "${CMAKE_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/Documentation/Commands/*.md")
foreach (page IN ITEMS README.md Documentation/UserGuide.md ${command_pages})
  get_filename_component(name "${page}" NAME_WE)
  if (page MATCHES "^Documentation/Commands/")
    set(name "Commands-${name}")
  endif ()
  add_test(NAME Mocap::Docs-${name}
    COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/doc_commands.py"
            --build "${CMAKE_BINARY_DIR}" --source "${CMAKE_SOURCE_DIR}" --data "${MOCAP_DATA_DIR}"
            --folder "${CMAKE_BINARY_DIR}/Testing/Docs/${name}" "${page}")
  set_tests_properties(Mocap::Docs-${name} PROPERTIES TIMEOUT 1200)
endforeach ()

add_test(NAME Mocap::Docs-Runner
  COMMAND "${MOCAP_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDocCommands.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}" "${MOCAP_DATA_DIR}"
          "${CMAKE_BINARY_DIR}/Testing/Docs/Runner")
