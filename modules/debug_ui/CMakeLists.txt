# Dear ImGui overlay: context + GLFW/OpenGL3 backends (Debian's libimgui carries both), a frame
# time history and reusable panels (frame stats, pass timings, shader errors, shadow switches).
penumbra_library(debug_ui
  SOURCES src/debug_ui.cpp src/panels.cpp
  DEPS penumbra::core penumbra::gpu PkgConfig::IMGUI glfw)
