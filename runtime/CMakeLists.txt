# The engine core. Order matters: a library may only use those added before it.
foreach(lib core ecs platform gpu assets module app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
    add_subdirectory(${lib})
  endif()
endforeach()
