# The GL fixture (shared headless context, debug-error check per test) is a library so that other
# GL test binaries (render, shadow) can link it: #include "gpu/gl_fixture.hpp".
add_library(penumbra_gl_testing STATIC gl_fixture.cpp)
target_link_libraries(penumbra_gl_testing PUBLIC penumbra_testing penumbra::gpu penumbra::platform)

penumbra_test(gpu
  SOURCES test_gl_requirement.cpp test_shader_source.cpp test_objects.cpp test_debug.cpp
          test_pass_timer.cpp test_shader_library.cpp
  DEPS penumbra_gl_testing)

# A missing GL context skips GL tests on a developer's machine and fails them in CI: both
# checked with EGL broken on purpose (glvnd pointed at no vendor).
foreach(_ci 0 1)
  add_test(NAME GlRequirement.without_egl_ci${_ci}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_gl_requirement.sh" "$<TARGET_FILE:test_gpu>"
            ${_ci})
  set_tests_properties(GlRequirement.without_egl_ci${_ci} PROPERTIES LABELS "gpu" TIMEOUT 60)
endforeach()
penumbra_benchmark(gpu SOURCES bench_gpu.cpp DEPS penumbra::gpu penumbra::platform)
