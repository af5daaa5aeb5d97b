# The shadow module's OpenGL passes (GL lives here, never in the CPU half or the ECS adapter).
penumbra_library(shadow_gpu
  SOURCES src/wedge_pass.cpp src/volume_pass.cpp src/debug_view.cpp src/hh_pass.cpp
          src/pcss_pass.cpp src/exact_pass.cpp src/hull_faces.cpp src/depth_copy.cpp
  DEPS penumbra::shadow penumbra::render penumbra::gpu)
