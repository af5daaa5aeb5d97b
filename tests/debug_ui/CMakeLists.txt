# modules/debug_ui: the frame history, and the ImGui overlay drawn headless into a framebuffer.
penumbra_test(debug_ui SOURCES test_debug_ui.cpp DEPS penumbra::debug_ui penumbra_gl_testing
  LABELS game)
