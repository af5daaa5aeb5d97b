penumbra_library(platform
  SOURCES src/input.cpp src/context.cpp src/context_egl.cpp src/context_glfw.cpp
          src/file_watcher.cpp src/heap.cpp
  DEPS penumbra::core glm::glm glfw OpenGL::EGL penumbra_glad)
