# The shadow module's ECS driver and GPU LI pass (GL lives here, never in the CPU half).
penumbra_library(shadow_gpu
  SOURCES src/shadow_system.cpp src/wedge_pass.cpp src/volume_pass.cpp src/debug_view.cpp
          src/hh_pass.cpp src/pcss_pass.cpp src/shadow_method.cpp
  DEPS penumbra::shadow penumbra::render penumbra::scene penumbra::ecs penumbra::gpu)
