# Module ABI, shared-library loading, crash guard and hot reload (see README.md).
penumbra_library(module
  SOURCES src/library.cpp src/crash_guard.cpp src/reloader.cpp src/module_host.cpp
  DEPS penumbra::core penumbra::ecs penumbra::platform
  PRIVATE_DEPS ${CMAKE_DL_LIBS})

# The C ABI header alone, for module libraries (which must not link the host's static libraries).
add_library(penumbra_module_api INTERFACE)
add_library(penumbra::module_api ALIAS penumbra_module_api)
target_include_directories(penumbra_module_api INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")

# penumbra_module(TARGET SOURCES ... [DEPS ...] [DEFINITIONS ...] [OUTPUT_NAME name]
#                 [ALLOW_GNU_UNIQUE]): a hot-reloadable module, a CMake MODULE library (no "lib"
# prefix) built with -fno-gnu-unique: GCC otherwise marks the static locals of inline functions
# and template statics STB_GNU_UNIQUE, and glibc never unmaps a library that defines one, so
# dlclose would keep the old code mapped. ALLOW_GNU_UNIQUE exists only for the test that proves it.
function(penumbra_module target)
  cmake_parse_arguments(ARG "ALLOW_GNU_UNIQUE" "OUTPUT_NAME" "SOURCES;DEPS;DEFINITIONS" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE penumbra_options penumbra::module_api ${ARG_DEPS})
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  if(NOT ARG_ALLOW_GNU_UNIQUE)
    target_compile_options(${target} PRIVATE -fno-gnu-unique)
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" POSITION_INDEPENDENT_CODE ON)
  if(ARG_OUTPUT_NAME)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
  endif()
endfunction()
