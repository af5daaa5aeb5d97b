# Shadow module tests (CPU, no GL context) and its benchmark.
add_library(penumbra_shadow_test_meshes STATIC meshes.cpp)
target_link_libraries(penumbra_shadow_test_meshes PUBLIC penumbra_options glm::glm)

penumbra_test(shadow
  SOURCES test_adjacency.cpp test_silhouette.cpp test_wedge.cpp test_hull.cpp test_li.cpp test_leak.cpp test_hard_shadow.cpp test_degenerate.cpp test_analytic.cpp test_corner.cpp test_frame.cpp test_reference_methods.cpp test_enclosure.cpp
          test_method.cpp test_exact.cpp
  DEPS penumbra::shadow penumbra_shadow_test_meshes)

penumbra_benchmark(shadow
  SOURCES bench_shadow.cpp
  DEPS penumbra::shadow penumbra_shadow_test_meshes)
