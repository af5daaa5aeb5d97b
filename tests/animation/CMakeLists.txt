# tests/animation: samplers, clips, poses, blending, palettes, morph targets and skinning on
# hand-made models, and the real glTF sample files through the importer (skipped without
# ../shared).
penumbra_test(animation
  SOURCES
    test_sampler.cpp
    test_clip.cpp
    test_pose.cpp
    test_blend.cpp
    test_palette.cpp
    test_morph.cpp
    test_skinning.cpp
    test_gltf_files.cpp
    test_scope.cpp
  DEPS penumbra::animation)

penumbra_benchmark(animation SOURCES bench_animation.cpp DEPS penumbra::animation)

# Per-character clips through the ECS: node extras read by the scene loader, one Animator per
# character (modules/animation/system); morph-only meshes under a mirroring node stay outward.
penumbra_test(animation_system
  SOURCES test_crowd_clips.cpp test_mirrored_morph.cpp
  DEPS penumbra::animation_system penumbra::scene penumbra::assets nlohmann_json::nlohmann_json)
