# penumbra-flythrough: the benchmark runner and report writer. The sources other than
# main.cpp form a small library so tests/flythrough can test the pure parts (stats, methods'
# parser, outputs) and run short sessions.
add_library(penumbra_flythrough_lib STATIC
  src/methods.cpp src/scene_setup.cpp src/procedural.cpp src/session.cpp src/progress.cpp
  src/stats.cpp src/system_info.cpp src/outputs.cpp src/report.cpp src/runner.cpp)
target_include_directories(penumbra_flythrough_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(penumbra_flythrough_lib PUBLIC penumbra_options penumbra::app
  penumbra::pipeline penumbra::assets penumbra::meshgen nlohmann_json::nlohmann_json PkgConfig::STB)

# Build type and revision at configure time (the revision is re-read from git at run time when
# the checkout is there). Only system_info.cpp sees them, so a new commit recompiles one file.
execute_process(COMMAND git -C "${CMAKE_SOURCE_DIR}" rev-parse --short=12 HEAD
  OUTPUT_VARIABLE _penumbra_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_source_files_properties(src/system_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "PENUMBRA_GIT_REVISION=\"${_penumbra_git_revision}\";PENUMBRA_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";PENUMBRA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")

add_executable(penumbra-flythrough src/main.cpp)
target_link_libraries(penumbra-flythrough PRIVATE penumbra_flythrough_lib CLI11::CLI11)
target_compile_definitions(penumbra-flythrough PRIVATE
  PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}"
  PENUMBRA_GENERATED_CONTENT_DIR="${PENUMBRA_GENERATED_CONTENT_DIR}")

# penumbra-soak: long headless runs with shader reloads; ctest runs a short one.
add_executable(penumbra-soak src/soak_main.cpp)
target_link_libraries(penumbra-soak PRIVATE penumbra_flythrough_lib CLI11::CLI11)
target_compile_definitions(penumbra-soak PRIVATE
  PENUMBRA_CONTENT_DIR="${PENUMBRA_CONTENT_DIR}"
  PENUMBRA_GENERATED_CONTENT_DIR="${PENUMBRA_GENERATED_CONTENT_DIR}")
add_dependencies(penumbra-soak penumbra_content)
