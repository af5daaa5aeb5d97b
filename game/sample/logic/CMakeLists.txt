# The game's rules (logic.hpp): no dependency beyond the C++ standard library, position-
# independent, so the same source can also be built as a MODULE library for hot reload.
penumbra_library(game_logic SOURCES src/logic.cpp)

# The same source as a hot-reloadable MODULE (runtime/module): penumbra-game loads
# <build>/game/sample/logic/module/game_logic.so and reloads it when it is rebuilt
# (`ninja penumbra_game_logic_module` while the game runs); the static library above is its
# fallback. Its own output folder, so the game's file watcher sees only this file.
penumbra_module(penumbra_game_logic_module SOURCES src/logic.cpp OUTPUT_NAME game_logic)
target_include_directories(penumbra_game_logic_module PRIVATE include)
set_target_properties(penumbra_game_logic_module PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/module")
