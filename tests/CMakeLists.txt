# One test binary per module, mirroring the tree. Shared helpers live in tests/testing.
add_library(penumbra_testing STATIC testing/test_main.cpp testing/paths.cpp testing/golden.cpp
            testing/requirement.cpp)
target_include_directories(penumbra_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(penumbra_testing PUBLIC penumbra_options penumbra::core GTest::gtest)
target_compile_definitions(penumbra_testing PRIVATE
  PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}"
  PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}"
  PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PENUMBRA_BINARY_DIR="${CMAKE_BINARY_DIR}")

foreach(dir core ecs platform gpu assets module app scene animation shadow shadow_gpu render pipeline
            debug_ui
            sample flythrough viewer tools fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
