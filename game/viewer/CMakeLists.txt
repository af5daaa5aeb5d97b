# penumbra-view: any glTF's soft shadows. The sources other than main.cpp form a library so
# tests/viewer can drive a headless viewer (open, a failed open, lights, the camera).
add_library(penumbra_viewer_lib STATIC
  src/viewer.cpp src/viewer_ui.cpp src/orbit_control.cpp src/light_editor.cpp)
target_include_directories(penumbra_viewer_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(penumbra_viewer_lib PUBLIC penumbra_options penumbra::app
  penumbra::pipeline penumbra::debug_ui penumbra::debug_ui_frame penumbra::assets
  PRIVATE PkgConfig::IMGUI nlohmann_json::nlohmann_json)

add_executable(penumbra-view src/main.cpp)
target_link_libraries(penumbra-view PRIVATE penumbra_viewer_lib CLI11::CLI11)
target_compile_definitions(penumbra-view PRIVATE
  PENUMBRA_SHADER_DIR="${PROJECT_SOURCE_DIR}/content/shaders")
