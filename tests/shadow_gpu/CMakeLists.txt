penumbra_test(shadow_gpu
  SOURCES test_wedge_pass.cpp test_reference_passes.cpp test_analytic_row.cpp test_robustness.cpp
          test_exact_pass.cpp test_hull_faces.cpp
          ../render/scene_fixture.cpp
  DEPS penumbra::pipeline penumbra_gl_testing
  LABELS gl)
# The robustness scenes include the generated skinned humanoid.
target_compile_definitions(test_shadow_gpu PRIVATE
  PENUMBRA_GENERATED_CONTENT_DIR="${PENUMBRA_GENERATED_CONTENT_DIR}")
if(TARGET penumbra_content)
  add_dependencies(test_shadow_gpu penumbra_content)
endif()
penumbra_benchmark(li_pass
  SOURCES bench_li_pass.cpp ../render/scene_fixture.cpp
  DEPS penumbra::pipeline penumbra::assets penumbra_gl_testing)
if(TARGET bench_li_pass)
  target_compile_definitions(bench_li_pass PRIVATE
    PENUMBRA_GENERATED_CONTENT="${CMAKE_BINARY_DIR}/content")
endif()
