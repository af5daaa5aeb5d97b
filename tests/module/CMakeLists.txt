# The module host's tests. The test modules are built here, at build time, as separate MODULE
# targets from one source; the tests copy them over a watched path (no compiler at test time).
function(_penumbra_test_module target)
  penumbra_module(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/modules")
endfunction()

_penumbra_test_module(test_module_v1 SOURCES test_module.c DEFINITIONS TEST_MODULE_VERSION=1)
_penumbra_test_module(test_module_v2 SOURCES test_module.c DEFINITIONS TEST_MODULE_VERSION=2)
_penumbra_test_module(test_module_crash SOURCES test_module.c
             DEFINITIONS TEST_MODULE_VERSION=3 TEST_MODULE_BROKEN=1)
_penumbra_test_module(test_module_bad_abi SOURCES test_module.c DEFINITIONS TEST_MODULE_BROKEN=2)
_penumbra_test_module(test_module_no_entry SOURCES test_module.c DEFINITIONS TEST_MODULE_BROKEN=3)
_penumbra_test_module(test_module_bad_layout SOURCES test_module.c DEFINITIONS TEST_MODULE_BROKEN=4)
_penumbra_test_module(test_module_bad_phase SOURCES test_module.c DEFINITIONS TEST_MODULE_BROKEN=5)
_penumbra_test_module(test_module_undefined SOURCES test_module.c DEFINITIONS TEST_MODULE_BROKEN=6)
_penumbra_test_module(test_module_sticky SOURCES test_module.c test_module_sticky.cpp
             DEFINITIONS TEST_MODULE_STICKY=1 ALLOW_GNU_UNIQUE)
set(_modules test_module_v1 test_module_v2 test_module_crash test_module_bad_abi
             test_module_no_entry test_module_bad_layout test_module_bad_phase test_module_undefined
             test_module_sticky)

penumbra_test(module
  SOURCES test_library.cpp test_crash_guard.cpp test_reload.cpp test_hot_table.cpp
          test_app_reload.cpp
  DEPS penumbra::module penumbra::app)
add_dependencies(test_module ${_modules})
target_compile_definitions(test_module PRIVATE
  TEST_MODULE_DIR="${CMAKE_CURRENT_BINARY_DIR}/modules")

penumbra_benchmark(module
  SOURCES bench_module.cpp
  DEPS penumbra::module)
if(TARGET bench_module)
  add_dependencies(bench_module test_module_v1 test_module_v2)
  target_compile_definitions(bench_module PRIVATE
    TEST_MODULE_DIR="${CMAKE_CURRENT_BINARY_DIR}/modules")
endif()
