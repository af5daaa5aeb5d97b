penumbra_test(shadow_gpu
  SOURCES test_wedge_pass.cpp test_reference_passes.cpp test_analytic_row.cpp
          ../render/scene_fixture.cpp
  DEPS penumbra::shadow_gpu penumbra::render penumbra::scene penumbra_gl_testing
  LABELS gl)
