# Engine features, each a library with one public header folder and its own tests.
foreach(mod scene animation shadow render debug_ui)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${mod}/CMakeLists.txt")
    add_subdirectory(${mod})
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/animation/system/CMakeLists.txt")
  add_subdirectory(animation/system)
endif()
# The shadow module's GL half builds on render; its CPU half (modules/shadow) has no GL.
add_subdirectory(shadow/system) # the ECS adapter: GL-free, like the module
add_subdirectory(shadow/gpu)
# The one frame sequence, over all of the above.
add_subdirectory(pipeline)
# The overlay pieces that read the frame.
add_subdirectory(debug_ui/frame)
