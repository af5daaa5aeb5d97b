penumbra_library(core
  SOURCES src/log.cpp src/check.cpp src/error.cpp src/arena.cpp src/jobs.cpp src/file.cpp src/image.cpp
  DEPS fmt::fmt Threads::Threads PNG::PNG)
