penumbra_library(assets
  SOURCES
    src/accessor.cpp
    src/extras.cpp
    src/geometry.cpp
    src/glb.cpp
    src/image_decode.cpp
    src/import.cpp
    src/import_animation.cpp
    src/import_material.cpp
    src/import_mesh.cpp
    src/import_scene.cpp
    src/save.cpp
    src/transform.cpp
  DEPS penumbra::core glm::glm nlohmann_json::nlohmann_json
  PRIVATE_DEPS TinyGLTF::TinyGLTF PkgConfig::STB)
