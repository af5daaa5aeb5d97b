penumbra_test(ecs
  SOURCES test_sparse_set.cpp test_storage.cpp test_registry.cpp test_view.cpp
          test_iteration.cpp test_hooks.cpp test_resources.cpp test_scheduler.cpp
          test_model.cpp
  DEPS penumbra::ecs)
penumbra_benchmark(ecs
  SOURCES bench_ecs.cpp
  DEPS penumbra::ecs)
