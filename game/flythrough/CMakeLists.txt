add_executable(penumbra-flythrough src/main.cpp src/scene_setup.cpp)
target_link_libraries(penumbra-flythrough PRIVATE penumbra_options penumbra::app penumbra::render
  penumbra::scene penumbra::assets penumbra::shadow_gpu penumbra::animation_system CLI11::CLI11)
target_compile_definitions(penumbra-flythrough PRIVATE
  PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}")
