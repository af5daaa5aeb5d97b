# What users run: content generators first (their output feeds the others).
foreach(dir tools flythrough compare sample viewer)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
