# The sample game (game/sample): its rules with a scripted host, the level and replay formats,
# headless replays of the real executable, and a real window driven by xdotool under Xvfb.
penumbra_test(game
  SOURCES test_logic.cpp test_level_replay.cpp test_headless.cpp
  DEPS penumbra::game_host penumbra::game_logic nlohmann_json::nlohmann_json
  LABELS game)
get_property(_content_dir GLOBAL PROPERTY PENUMBRA_GENERATED_CONTENT_DIR)
target_compile_definitions(test_game PRIVATE
  PENUMBRA_GAME_EXE="$<TARGET_FILE:penumbra-game>"
  PENUMBRA_GAME_CONTENT="${_content_dir}")
add_dependencies(test_game penumbra-game)

# Exit code 77 = skipped (no xvfb-run or xdotool; in CI that fails instead).
add_test(NAME GameXvfb.drive_window
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_drive.sh" "$<TARGET_FILE:penumbra-game>"
          "${CMAKE_CURRENT_BINARY_DIR}/xvfb")
set_tests_properties(GameXvfb.drive_window PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240
  LABELS "game;xvfb")
# Under ASan: Mesa's GLX/DRI driver is unloaded before LeakSanitizer runs, so what it keeps until
# exit shows up as leaks from "<unknown module>" that no suppression can name. Leaks of our own
# code are checked by every headless test; this one checks the window.
# Shader hot reload in the game's window (the same script as the flythrough's).
add_test(NAME GameXvfb.shader_reload_in_window
  COMMAND bash "${CMAKE_SOURCE_DIR}/tests/testing/xvfb_reload.sh" game
          "$<TARGET_FILE:penumbra-game>" "${CMAKE_SOURCE_DIR}/content"
          "${CMAKE_CURRENT_BINARY_DIR}/xvfb_reload")
set_tests_properties(GameXvfb.shader_reload_in_window PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240
  LABELS "game;xvfb" RUN_SERIAL TRUE)
if(PENUMBRA_SANITIZE)
  set_tests_properties(GameXvfb.drive_window GameXvfb.shader_reload_in_window PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
