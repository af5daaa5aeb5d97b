penumbra_test(render
  SOURCES test_renderer.cpp test_shadowed_golden.cpp test_sidedness_golden.cpp scene_fixture.cpp
  DEPS penumbra::render penumbra::scene penumbra::pipeline penumbra_gl_testing
  LABELS gl golden)
