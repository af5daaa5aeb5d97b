penumbra_test(assets
  SOURCES
    gltf_builder.cpp
    test_shared_files.cpp
    test_sparse.cpp
    test_bad_input.cpp
    test_import_features.cpp
    test_roundtrip.cpp
    test_geometry.cpp
    test_extras.cpp
  DEPS penumbra::assets nlohmann_json::nlohmann_json PkgConfig::STB)

penumbra_benchmark(assets
  SOURCES bench_assets.cpp
  DEPS penumbra::assets penumbra_testing)
