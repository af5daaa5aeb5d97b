penumbra_test(render
  SOURCES test_renderer.cpp scene_fixture.cpp
  DEPS penumbra::render penumbra::scene penumbra_gl_testing
  LABELS gl golden)
