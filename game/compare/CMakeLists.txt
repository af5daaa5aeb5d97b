# penumbra-compare: every shadow method on one scene and camera against the Heckbert/Herf
# reference; LI images, heat maps, error tables (issue 5).
add_executable(penumbra-compare src/main.cpp src/scene_setup.cpp)
target_link_libraries(penumbra-compare PRIVATE penumbra_options penumbra::app penumbra::render
  penumbra::scene penumbra::assets penumbra::shadow_gpu nlohmann_json::nlohmann_json
  CLI11::CLI11)
target_compile_definitions(penumbra-compare PRIVATE PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}")
