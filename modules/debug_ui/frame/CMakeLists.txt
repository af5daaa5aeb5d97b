# The overlay pieces that read the frame itself (FramePipeline, Renderer): the shadow switches
# applied to the frame, the pass-time table fed from it, the method list from the shadow
# module's parser. Every runner with a debug overlay (the game, the viewer) draws these.
penumbra_library(debug_ui_frame
  SOURCES src/frame_panels.cpp
  DEPS penumbra::debug_ui penumbra::pipeline
  PRIVATE_DEPS PkgConfig::IMGUI)
