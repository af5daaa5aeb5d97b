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
