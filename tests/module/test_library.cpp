// Library (dlopen RAII) and the /proc/self checks the Reloader relies on.
#include "module_fixture.hpp"

#include "penumbra/module/library.hpp"
#include "penumbra/module/module_api.h"

namespace penumbra::test {
namespace {
namespace fs = std::filesystem;

TEST(Library, MissingFileIsAModuleLoadError) {
    auto lib = module::Library::open(scratch_dir() / "nope.so");
    ASSERT_FALSE(lib.has_value());
    EXPECT_EQ(lib.error().code, Errc::ModuleLoad);
    EXPECT_NE(lib.error().message.find("nope.so"), std::string::npos) << lib.error().message;
}

TEST(Library, OpensFindsSymbolsAndUnmapsOnClose) {
    // A private copy, so no other test's mapping of the same file can confuse the check.
    const fs::path copy = scratch_dir() / "v1.so";
    fs::copy_file(test_module("test_module_v1"), copy);
    {
        // Warm up: the first dlopen of the process makes the dynamic linker (and, under ASan,
        // the sanitizer's allocator) map memory it keeps.
        const fs::path other = copy.parent_path().parent_path() / "warm-up.so";
        fs::copy_file(test_module("test_module_v2"), other, fs::copy_options::overwrite_existing);
        ASSERT_TRUE(module::Library::open(other).has_value());
    }
    const size_t maps_before = module::count_mappings();
    ASSERT_GT(maps_before, 0u);
    EXPECT_FALSE(module::is_mapped(copy));
    {
        auto lib = module::Library::open(copy);
        ASSERT_TRUE(lib.has_value()) << lib.error().message;
        EXPECT_TRUE(module::is_mapped(copy));
        EXPECT_GT(module::count_mappings(), maps_before);
        auto entry = lib->symbol(PENUMBRA_MODULE_ENTRY_NAME);
        ASSERT_TRUE(entry.has_value()) << entry.error().message;
        const auto api = reinterpret_cast<PenumbraModuleEntryFn>(*entry)();
        EXPECT_EQ(api->abi_version, PENUMBRA_MODULE_ABI_VERSION);
        EXPECT_STREQ(api->name, "test");
        auto missing = lib->symbol("no_such_symbol");
        ASSERT_FALSE(missing.has_value());
        EXPECT_NE(missing.error().message.find("no_such_symbol"), std::string::npos);

        module::Library moved = std::move(*lib);
        EXPECT_FALSE(lib->is_open());
        EXPECT_TRUE(moved.is_open());
    } // closed here
    EXPECT_FALSE(module::is_mapped(copy));
    EXPECT_EQ(module::count_mappings(copy), 0u);
#ifndef __SANITIZE_ADDRESS__
    // Under ASan the sanitizer's allocator maps memory of its own between the two counts.
    EXPECT_EQ(module::count_mappings(), maps_before);
#endif
}

TEST(Library, DeletedFileStillCountsAsMapped) {
    const fs::path copy = scratch_dir() / "v2.so";
    fs::copy_file(test_module("test_module_v2"), copy);
    auto lib = module::Library::open(copy);
    ASSERT_TRUE(lib.has_value());
    fs::remove(copy); // the kernel now shows "<path> (deleted)"
    EXPECT_TRUE(module::is_mapped(copy));
    EXPECT_TRUE(lib->close());
    EXPECT_FALSE(module::is_mapped(copy));
}

TEST(Library, ResidentBytesIsPlausible) {
    const size_t rss = module::resident_bytes();
    EXPECT_GT(rss, 1u << 20); // a gtest binary is more than 1 MiB resident
    EXPECT_LT(rss, size_t(64) << 30);
}

} // namespace
} // namespace penumbra::test
