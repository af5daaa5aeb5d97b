# Tests of penumbra-flythrough (game/flythrough): statistics, the method parser, the output
# writers, a short session along a path (headless GL) and the command line end to end.
penumbra_test(flythrough
  SOURCES test_stats.cpp test_methods.cpp test_outputs.cpp test_session.cpp test_cli.cpp
  DEPS penumbra_flythrough_lib nlohmann_json::nlohmann_json
  LABELS gl)
target_compile_definitions(test_flythrough PRIVATE
  PENUMBRA_FLYTHROUGH_EXE="$<TARGET_FILE:penumbra-flythrough>"
  PENUMBRA_GENERATED_CONTENT_DIR="${PENUMBRA_GENERATED_CONTENT_DIR}")
add_dependencies(test_flythrough penumbra-flythrough)
if(TARGET penumbra_content)
  add_dependencies(test_flythrough penumbra_content) # the CLI tests use generated scenes
endif()

# A short soak: 300 frames with every shader reloaded every 50; memory and GL errors
# checked by the tool itself, frame-time growth only reported (no timing verdicts in tests). The
# 20,000-frame run is manual: see the tool's header.
add_test(NAME Soak.ShortRunWithShaderReloads
  COMMAND penumbra-soak --frames 300 --block 100 --reload-every 50 --size 96 --no-time-check)
set_tests_properties(Soak.ShortRunWithShaderReloads PROPERTIES LABELS "gl;flythrough" TIMEOUT 300)

# Shader hot reload in the window (exit code 77 = skipped: no xvfb-run or xdotool; in CI that
# fails instead).
add_test(NAME FlythroughXvfb.shader_reload_in_window
  COMMAND bash "${CMAKE_SOURCE_DIR}/tests/testing/xvfb_reload.sh" flythrough
          "$<TARGET_FILE:penumbra-flythrough>" "${CMAKE_SOURCE_DIR}/content"
          "${CMAKE_CURRENT_BINARY_DIR}/xvfb_reload"
          --scene "${PENUMBRA_GENERATED_CONTENT_DIR}/fig13_cylinders.gltf")
set_tests_properties(FlythroughXvfb.shader_reload_in_window PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 240 LABELS "flythrough;xvfb" RUN_SERIAL TRUE)
if(PENUMBRA_SANITIZE) # Mesa's GLX driver is unloaded before LeakSanitizer runs (see tests/sample)
  set_tests_properties(FlythroughXvfb.shader_reload_in_window PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
