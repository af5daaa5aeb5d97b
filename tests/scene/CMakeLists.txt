# Tests of modules/scene that need no GL context: camera paths (parser, interpolation) and the
# animation hints read from the imported node extras; mirrored nodes keep outward winding.
penumbra_test(scene
  SOURCES test_camera_path.cpp test_node_extras.cpp test_handedness.cpp
  DEPS penumbra::scene)
target_compile_definitions(test_scene PRIVATE
  PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
