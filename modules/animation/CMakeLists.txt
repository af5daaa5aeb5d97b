# modules/animation: clip sampling, blending, joint palettes, morph targets and CPU skinning.
# Pure functions over the engine-native glTF structs (penumbra::assets, model.hpp); no GL, no ECS.
penumbra_library(animation
  SOURCES
    src/sampler.cpp
    src/clip.cpp
    src/pose.cpp
    src/scope.cpp
    src/blend.cpp
    src/palette.cpp
    src/morph.cpp
    src/skinning_reference.cpp
    src/skinning_input.cpp
    src/skinning_fast.cpp
    src/skinning_fast_sse2.cpp
    src/skinning_fast_avx2.cpp
  DEPS penumbra::core penumbra::assets glm::glm)
# The AVX2 + FMA kernel; skin_fast calls it only after checking the CPU (__builtin_cpu_supports).
set_source_files_properties(src/skinning_fast_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
