# The sample game's level (game/sample): terrain, props and moving orbs as glTF, plus a JSON
# sidecar with what glTF cannot say (start, goal, light paths, heightfield, colliders). Written
# into ${PENUMBRA_GENERATED_CONTENT_DIR} by target penumbra_game_content (part of ALL).
add_executable(penumbra-gen-level gen_level_main.cpp level_gen.cpp)
target_link_libraries(penumbra-gen-level PRIVATE penumbra::meshgen penumbra::contentgen CLI11::CLI11
  nlohmann_json::nlohmann_json)

set(_level_files "${PENUMBRA_GENERATED_CONTENT_DIR}/game_level.gltf"
                 "${PENUMBRA_GENERATED_CONTENT_DIR}/game_level.bin"
                 "${PENUMBRA_GENERATED_CONTENT_DIR}/game_level.json"
                 "${PENUMBRA_GENERATED_CONTENT_DIR}/game_hero.gltf"
                 "${PENUMBRA_GENERATED_CONTENT_DIR}/game_hero.bin")
set(PENUMBRA_GAME_LEVEL_FILES ${_level_files} CACHE INTERNAL "Files penumbra_game_content writes")
add_custom_command(OUTPUT ${_level_files}
  COMMAND penumbra-gen-level --out "${PENUMBRA_GENERATED_CONTENT_DIR}"
  DEPENDS penumbra-gen-level
  COMMENT "Generating the game level into ${PENUMBRA_GENERATED_CONTENT_DIR}" VERBATIM)
add_custom_target(penumbra_game_content ALL DEPENDS ${_level_files})
