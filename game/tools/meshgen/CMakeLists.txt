# Welded closed primitives, polygon/glyph extrusion, noise and the glTF writer: the building
# blocks of the content generators, also used by tests and the sample game's level.
penumbra_library(meshgen
  SOURCES src/mesh.cpp src/topology.cpp src/primitives.cpp src/polygon.cpp src/glyphs.cpp
          src/noise.cpp src/gltf_writer.cpp
  DEPS penumbra::core glm::glm nlohmann_json::nlohmann_json)
