# Tests of modules/scene that need no GL context: camera paths (parser, interpolation), the near
# radius, the animation hints read from the imported node extras, the frame's light list;
# mirrored nodes keep outward winding.
penumbra_test(scene
  SOURCES test_camera_path.cpp test_camera.cpp test_node_extras.cpp test_handedness.cpp
          test_lights.cpp
  DEPS penumbra::scene)
target_compile_definitions(test_scene PRIVATE
  PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
