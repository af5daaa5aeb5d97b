penumbra_test(core
  SOURCES test_log.cpp test_check.cpp test_handle.cpp test_arena.cpp test_jobs.cpp test_file.cpp test_image.cpp)
