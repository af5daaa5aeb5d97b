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
  DEPS penumbra::animation)

penumbra_benchmark(animation SOURCES bench_animation.cpp DEPS penumbra::animation)
