# Host-side pieces the executable and the tests share: level data, input mapping, replays.
penumbra_library(game_host
  SOURCES src/level.cpp src/replay.cpp src/input_map.cpp
  DEPS penumbra::game_logic penumbra::shadow penumbra::core penumbra::platform nlohmann_json::nlohmann_json)
