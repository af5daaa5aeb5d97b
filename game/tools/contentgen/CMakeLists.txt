# The humanoid (skeleton, skinned mesh, clips) and the scenes, built in memory for the two
# generator executables and the tests.
penumbra_library(contentgen
  SOURCES src/humanoid_rig.cpp src/humanoid_clips.cpp src/humanoid_gltf.cpp src/props.cpp
          src/scenes.cpp
  DEPS penumbra::meshgen)
