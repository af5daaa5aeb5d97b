# Tests of the content generators (game/tools): primitives, polygons, the glTF writer, the
# humanoid and every generated scene.
set(_sources test_topology.cpp test_primitives.cpp test_polygon.cpp test_gltf_writer.cpp
             test_humanoid.cpp test_scenes.cpp gltf_check.cpp)
set(_deps penumbra::contentgen TinyGLTF::TinyGLTF)
if(TARGET penumbra_assets)
  # The engine's importer exists: every generated file must load through it without warnings.
  list(APPEND _sources test_assets_load.cpp)
  list(APPEND _deps penumbra::assets)
endif()
penumbra_test(tools SOURCES ${_sources} DEPS ${_deps})
target_compile_definitions(test_tools PRIVATE
  PENUMBRA_GENERATED_CONTENT_DIR="${PENUMBRA_GENERATED_CONTENT_DIR}")
if(TARGET penumbra_content)
  add_dependencies(test_tools penumbra_content)
endif()
