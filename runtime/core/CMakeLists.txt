penumbra_library(core
  SOURCES src/log.cpp src/check.cpp src/error.cpp src/arena.cpp src/jobs.cpp src/file.cpp
  DEPS fmt::fmt Threads::Threads)
