#include "testing/paths.hpp"

#include <cstdlib>

namespace penumbra::test {
namespace fs = std::filesystem;

fs::path source_dir() {
    return PENUMBRA_SOURCE_DIR;
}
fs::path content_dir() {
    return PENUMBRA_CONTENT_DIR;
}
fs::path binary_dir() {
    return PENUMBRA_BINARY_DIR;
}

fs::path shared_dir() {
    if (const char* env = std::getenv("PENUMBRA_SHARED_DIR"); env && *env) return env;
    return fs::weakly_canonical(fs::path(PENUMBRA_SHARED_DIR));
}

bool shared_available() {
    return fs::is_directory(shared_dir() / "assets" / "gltf");
}

fs::path shared_gltf(const std::string& rel) {
    return shared_dir() / "assets" / "gltf" / rel;
}

fs::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
    for (char& c : name)
        if (c == '/') c = '_';
    fs::path dir = binary_dir() / "test-scratch" / name;
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    return dir;
}

} // namespace penumbra::test
