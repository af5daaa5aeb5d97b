# Content generators: the procedural humanoid and the paper's test scenes, written as glTF 2.0.
# Building `penumbra_content` (part of ALL) writes every file into ${CMAKE_BINARY_DIR}/content/;
# others find that folder in the cache variable PENUMBRA_GENERATED_CONTENT_DIR (and the global
# property of the same name) and the file list in PENUMBRA_GENERATED_CONTENT_FILES.
add_subdirectory(meshgen)
add_subdirectory(contentgen)

add_executable(penumbra-gen-humanoid gen_humanoid_main.cpp)
target_link_libraries(penumbra-gen-humanoid PRIVATE penumbra::contentgen CLI11::CLI11)
add_executable(penumbra-gen-scenes gen_scenes_main.cpp)
target_link_libraries(penumbra-gen-scenes PRIVATE penumbra::contentgen CLI11::CLI11)

set(PENUMBRA_GENERATED_CONTENT_DIR "${CMAKE_BINARY_DIR}/content" CACHE INTERNAL
    "Folder the content generators write into (target penumbra_content)")
set_property(GLOBAL PROPERTY PENUMBRA_GENERATED_CONTENT_DIR "${PENUMBRA_GENERATED_CONTENT_DIR}")

set(_dir "${PENUMBRA_GENERATED_CONTENT_DIR}")
set(_scenes fig12_spheres_logo fig13_cylinders fig14_landscape fig16_two_lights grid_spheres
            crowd default)
set(_scene_files "")
foreach(s ${_scenes})
  list(APPEND _scene_files "${_dir}/${s}.gltf" "${_dir}/${s}.bin")
endforeach()
set(_humanoid_files "${_dir}/humanoid.gltf" "${_dir}/humanoid.bin")
set(PENUMBRA_GENERATED_CONTENT_FILES ${_humanoid_files} ${_scene_files} CACHE INTERNAL
    "Every file target penumbra_content writes")

# The generators are deterministic, so rerunning them after a rebuild rewrites identical bytes.
add_custom_command(OUTPUT ${_humanoid_files}
  COMMAND penumbra-gen-humanoid --out "${_dir}"
  DEPENDS penumbra-gen-humanoid
  COMMENT "Generating the humanoid into ${_dir}" VERBATIM)
add_custom_command(OUTPUT ${_scene_files}
  COMMAND penumbra-gen-scenes --out "${_dir}"
  DEPENDS penumbra-gen-scenes
  COMMENT "Generating the test scenes into ${_dir}" VERBATIM)
add_custom_target(penumbra_content ALL DEPENDS ${_humanoid_files} ${_scene_files})
add_subdirectory(level) # the sample game level (game/tools/level)
