# Tests of penumbra-view (game/viewer): a headless viewer (a shared sample's shadow on the added
# ground, a broken file keeping the model, lights, the method list), the orbit camera under
# scripted input, the command line end to end, and the real window dragged under Xvfb.
penumbra_test(viewer
  SOURCES test_viewer.cpp test_orbit_control.cpp test_cli.cpp
  DEPS penumbra_viewer_lib
  LABELS gl viewer)
target_compile_definitions(test_viewer PRIVATE PENUMBRA_VIEW_EXE="$<TARGET_FILE:penumbra-view>")
add_dependencies(test_viewer penumbra-view)

get_property(_content_dir GLOBAL PROPERTY PENUMBRA_GENERATED_CONTENT_DIR)
# Exit code 77 = skipped (no xvfb-run or xdotool; in CI that fails instead).
add_test(NAME ViewerXvfb.drag_orbits_the_view
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_drag.sh" "$<TARGET_FILE:penumbra-view>"
          "${_content_dir}/humanoid.gltf" "${CMAKE_CURRENT_BINARY_DIR}/xvfb")
set_tests_properties(ViewerXvfb.drag_orbits_the_view PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240
  LABELS "viewer;xvfb")
if(PENUMBRA_SANITIZE) # Mesa's GLX driver leaks what LeakSanitizer cannot name (tests/sample)
  set_tests_properties(ViewerXvfb.drag_orbits_the_view PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
