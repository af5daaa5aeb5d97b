# libFuzzer targets. Clang only: with any other compiler PENUMBRA_FUZZ is
# ignored, so gcc builds never see these targets. Configure a separate build tree:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPENUMBRA_FUZZ=ON
# Every Penumbra library in that tree is then compiled with coverage instrumentation and
# ASan+UBSan, so the fuzzer sees inside runtime/assets and modules/shadow, not just the driver.
option(PENUMBRA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT PENUMBRA_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "PENUMBRA_FUZZ needs clang (CXX is ${CMAKE_CXX_COMPILER_ID}): fuzz targets skipped")
  return()
endif()

# Instrument everything that links penumbra_options (all our libraries). fuzzer-no-link adds the
# coverage hooks without libFuzzer's main(); the fuzz executables link the real runtime below.
target_compile_options(penumbra_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-sanitize-recover=undefined
                                                  -fno-omit-frame-pointer)
target_link_options(penumbra_options INTERFACE -fsanitize=address,undefined)

function(penumbra_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE penumbra_options ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

penumbra_fuzzer(gltf SOURCES fuzz_gltf.cpp DEPS penumbra::assets)
penumbra_fuzzer(wedge SOURCES fuzz_wedge.cpp DEPS penumbra::shadow)
# The camera-path parser is pure (no ECS, no GL): its one source file is compiled in directly, so
# this target does not depend on the rest of penumbra_scene building with this clang.
set(camera_path_src "${CMAKE_SOURCE_DIR}/modules/scene/src/camera_path.cpp")
if(EXISTS "${camera_path_src}")
  penumbra_fuzzer(camera_path SOURCES fuzz_camera_path.cpp "${camera_path_src}"
                  DEPS penumbra::core glm::glm)
  target_include_directories(fuzz_camera_path PRIVATE "${CMAKE_SOURCE_DIR}/modules/scene/include")
endif()

add_custom_target(penumbra_fuzzers DEPENDS fuzz_gltf fuzz_wedge
                  $<$<TARGET_EXISTS:fuzz_camera_path>:fuzz_camera_path>)
