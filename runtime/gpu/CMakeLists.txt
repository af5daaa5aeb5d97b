penumbra_library(gpu
  SOURCES src/gl_object.cpp src/buffer.cpp src/texture.cpp src/framebuffer.cpp
          src/vertex_array.cpp src/query.cpp src/program.cpp src/debug.cpp src/pass_timer.cpp
          src/shader_source.cpp src/shader_library.cpp src/caps.cpp
  DEPS penumbra::core penumbra::platform penumbra_glad glm::glm)
