# Shadow module, CPU half: adjacency, silhouettes, penumbra wedges, the LI evaluation model and
# brute-force references. No GL in here (the GPU LI pass is gpu/, built by modules/CMakeLists).
penumbra_library(shadow
  SOURCES src/adjacency.cpp src/silhouette.cpp src/wedge.cpp src/frame.cpp src/visibility.cpp
          src/reference.cpp src/point_volume.cpp src/light_samples.cpp src/image_metrics.cpp
          src/hull.cpp src/hull_clip.cpp src/enclosure.cpp src/method.cpp src/exact.cpp
  DEPS penumbra::core glm::glm)
# The ray test's edge functions must negate exactly between the two triangles of an edge: no
# fused multiply-add contraction there (GCC contracts by default on aarch64 or with -mfma).
set_source_files_properties(src/enclosure.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
