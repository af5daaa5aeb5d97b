# Helpers that give every Penumbra target the same warnings, sanitizers and layout.

add_library(penumbra_options INTERFACE)
target_compile_options(penumbra_options INTERFACE -Wall -Wextra)
target_compile_definitions(penumbra_options INTERFACE GLM_ENABLE_EXPERIMENTAL)
if(PENUMBRA_SANITIZE)
  target_compile_options(penumbra_options INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(penumbra_options INTERFACE -fsanitize=address,undefined)
endif()

# penumbra_library(NAME SOURCES ... [DEPS ...]): a static library whose public headers live in
# <dir>/include/penumbra/<name>/ and whose sources live in <dir>/src/.
function(penumbra_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(penumbra_${name} STATIC ${ARG_SOURCES})
  add_library(penumbra::${name} ALIAS penumbra_${name})
  target_include_directories(penumbra_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
  target_link_libraries(penumbra_${name} PUBLIC penumbra_options ${ARG_DEPS}
                                         PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(penumbra_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# penumbra_test(NAME SOURCES ... [DEPS ...] [LABELS ...]): one GoogleTest binary per module.
function(penumbra_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE penumbra_options penumbra_testing ${ARG_DEPS})
  gtest_discover_tests(test_${name}
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    DISCOVERY_TIMEOUT 60
    TEST_LIST test_${name}_TESTS)
  # Labels and timeout from a file ctest reads after the discovered tests: passed through
  # gtest_discover_tests' PROPERTIES, the label list spills into further key/value pairs (every
  # label but the first lost, TIMEOUT taken for a value and never set).
  set(_props "${CMAKE_CURRENT_BINARY_DIR}/test_${name}_properties.cmake")
  file(WRITE "${_props}" "if(test_${name}_TESTS)\n  set_tests_properties(\${test_${name}_TESTS} "
                         "PROPERTIES LABELS \"${name};${ARG_LABELS}\" TIMEOUT 300)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_props}")
endfunction()

# penumbra_benchmark(NAME SOURCES ... [DEPS ...]): a Google Benchmark binary, bench_<name>.
function(penumbra_benchmark name)
  if(NOT PENUMBRA_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE penumbra_options benchmark::benchmark ${ARG_DEPS})
endfunction()
