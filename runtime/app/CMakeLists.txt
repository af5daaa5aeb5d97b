penumbra_library(app
  SOURCES src/app.cpp
  DEPS penumbra::core penumbra::ecs penumbra::platform penumbra::gpu)
