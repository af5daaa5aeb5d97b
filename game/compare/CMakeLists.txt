# penumbra-compare: every shadow method on one scene and camera against the Heckbert/Herf
# reference; LI images, heat maps, error tables, the PCSS sweep and the paper's figures.
add_library(penumbra_compare_canvas STATIC src/canvas.cpp)
target_include_directories(penumbra_compare_canvas PUBLIC src)
target_link_libraries(penumbra_compare_canvas PUBLIC penumbra::core PRIVATE penumbra_options)

add_executable(penumbra-compare src/main.cpp src/compare.cpp src/sweep.cpp src/figures.cpp
  src/session.cpp)
target_link_libraries(penumbra-compare PRIVATE penumbra_options penumbra_compare_canvas
  penumbra::app penumbra::pipeline penumbra::assets
  penumbra::meshgen nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(penumbra-compare PRIVATE PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}"
  PENUMBRA_CONTENT_BUILD_DIR="${CMAKE_BINARY_DIR}/content")

if(PENUMBRA_TESTS)
  penumbra_test(compare_canvas SOURCES tests/test_canvas.cpp DEPS penumbra_compare_canvas)
endif()
