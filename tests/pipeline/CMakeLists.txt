# modules/pipeline: the one frame sequence (stage order, the frame's light list reaching every
# shadow method, hot reload polled by the frame itself).
penumbra_test(pipeline
  SOURCES test_frame_pipeline.cpp ../render/scene_fixture.cpp
  DEPS penumbra::pipeline penumbra_gl_testing
  LABELS gl)
