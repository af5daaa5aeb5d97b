# The frame sequence every executable and GPU test runs (transforms, skinning, lights, shadows,
# render) and the shadow-method configuration that belongs to it.
penumbra_library(pipeline
  SOURCES src/frame_pipeline.cpp src/method_setup.cpp
  DEPS penumbra::shadow_system penumbra::shadow_gpu penumbra::render penumbra::animation_system
       penumbra::scene)
