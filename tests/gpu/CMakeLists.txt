# The GL fixture (shared headless context, debug-error check per test) is a library so that other
# GL test binaries (render, shadow) can link it: #include "gpu/gl_fixture.hpp".
add_library(penumbra_gl_testing STATIC gl_fixture.cpp)
target_link_libraries(penumbra_gl_testing PUBLIC penumbra_testing penumbra::gpu penumbra::platform)

penumbra_test(gpu
  SOURCES test_shader_source.cpp test_objects.cpp test_debug.cpp test_pass_timer.cpp
          test_shader_library.cpp
  DEPS penumbra_gl_testing)
penumbra_benchmark(gpu SOURCES bench_gpu.cpp DEPS penumbra::gpu penumbra::platform)
