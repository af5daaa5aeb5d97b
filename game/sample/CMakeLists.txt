# The playable sample game. Its rules live in logic/ (penumbra_game_logic: plain functions over
# host-owned data behind a C table, see logic.hpp), linked statically here; the host owns the
# window, the registry, GL, assets and the GameState (host/: level, input, replays; src/: the
# executable).
add_subdirectory(logic)
add_subdirectory(host)

get_property(_content_dir GLOBAL PROPERTY PENUMBRA_GENERATED_CONTENT_DIR)
add_executable(penumbra-game src/main.cpp src/game.cpp src/hud.cpp src/logic_loader.cpp)
target_link_libraries(penumbra-game PRIVATE penumbra_options penumbra::game_host
  penumbra::game_logic penumbra::app penumbra::pipeline penumbra::assets penumbra::debug_ui
  penumbra::debug_ui_frame
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(penumbra-game PRIVATE
  PENUMBRA_GENERATED_CONTENT_DIR="${_content_dir}"
  PENUMBRA_SHADER_DIR="${PROJECT_SOURCE_DIR}/content/shaders")
# Hot reload of the logic (src/logic_loader.cpp): the module build is loaded and watched.
target_link_libraries(penumbra-game PRIVATE penumbra::module)
target_compile_definitions(penumbra-game PRIVATE
  PENUMBRA_GAME_LOGIC_MODULE="$<TARGET_FILE:penumbra_game_logic_module>")
add_dependencies(penumbra-game penumbra_game_logic_module)
# The level and the character are generated at build time.
add_dependencies(penumbra-game penumbra_content penumbra_game_content)
