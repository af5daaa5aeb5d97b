# Tests of modules/scene that need no GL context: camera paths (parser, interpolation).
penumbra_test(scene
  SOURCES test_camera_path.cpp
  DEPS penumbra::scene)
target_compile_definitions(test_scene PRIVATE
  PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
