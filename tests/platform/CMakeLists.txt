penumbra_test(platform
  SOURCES test_input.cpp test_file_watcher.cpp test_context.cpp test_heap.cpp
  DEPS penumbra::platform)
