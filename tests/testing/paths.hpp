// Where tests find things: the project's content/, the shared assets beside the checkout (which
// may be absent: use PENUMBRA_REQUIRE_SHARED to skip cleanly), and a scratch dir per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

namespace penumbra::test {

std::filesystem::path source_dir();
std::filesystem::path content_dir();
std::filesystem::path binary_dir();
// ../shared beside the checkout, or the PENUMBRA_SHARED_DIR environment variable.
std::filesystem::path shared_dir();
bool shared_available();
// ../shared/assets/gltf/<rel>
std::filesystem::path shared_gltf(const std::string& rel);
// A fresh empty directory under the build tree named after the running test.
std::filesystem::path scratch_dir();

} // namespace penumbra::test

#define PENUMBRA_REQUIRE_SHARED()                                                                  \
    do {                                                                                           \
        if (!::penumbra::test::shared_available())                                                 \
            GTEST_SKIP() << "../shared/assets not found at " << ::penumbra::test::shared_dir()     \
                         << "; skipping";                                                          \
    } while (0)
