#include "testing/golden.hpp"

#include "testing/paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace penumbra::test {
namespace fs = std::filesystem;

::testing::AssertionResult matches_golden(const Image8& actual, const fs::path& golden_rel,
                                          GoldenTolerance tol, GoldenResult* out) {
    fs::path golden = golden_rel.is_absolute() ? golden_rel : source_dir() / golden_rel;
    fs::path out_dir = binary_dir() / "test-output";
    fs::create_directories(out_dir);
    std::string stem = golden.stem().string();
    GoldenResult r;
    r.actual_path = out_dir / (stem + ".actual.png");
    r.diff_path = out_dir / (stem + ".diff.png");

    const char* accept = std::getenv("PENUMBRA_ACCEPT_GOLDENS");
    if (accept && std::strcmp(accept, "1") == 0) {
        fs::create_directories(golden.parent_path());
        if (auto s = write_png(golden, actual); !s)
            return ::testing::AssertionFailure() << s.error().message;
        if (out) *out = r;
        return ::testing::AssertionSuccess() << "accepted " << golden;
    }

    auto expected = read_png(golden, actual.channels);
    if (!expected) {
        (void)write_png(r.actual_path, actual);
        return ::testing::AssertionFailure()
               << "golden " << golden << " unreadable: " << expected.error().message
               << "; actual written to " << r.actual_path
               << " (accept with PENUMBRA_ACCEPT_GOLDENS=1)";
    }
    if (expected->width != actual.width || expected->height != actual.height) {
        (void)write_png(r.actual_path, actual);
        return ::testing::AssertionFailure()
               << "size " << actual.width << "x" << actual.height << " != golden "
               << expected->width << "x" << expected->height << "; actual: " << r.actual_path;
    }
    Image8 diff(actual.width, actual.height, 3);
    size_t differing = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            int m = 0;
            for (int c = 0; c < actual.channels; ++c)
                m = std::max(m, std::abs(int(actual.at(x, y, c)) - int(expected->at(x, y, c))));
            r.max_channel_diff = std::max(r.max_channel_diff, m);
            bool bad = m > tol.per_channel;
            differing += bad;
            // Heat-map: differing pixels red (brighter = larger), matching pixels dim gray.
            uint8_t g = uint8_t(actual.at(x, y, 0) / 4);
            diff.at(x, y, 0) = bad ? uint8_t(std::min(255, 96 + m * 4)) : g;
            diff.at(x, y, 1) = bad ? 0 : g;
            diff.at(x, y, 2) = bad ? 0 : g;
        }
    r.differing_fraction = double(differing) / (double(actual.width) * actual.height);
    if (out) *out = r;
    if (r.differing_fraction > tol.max_differing) {
        (void)write_png(r.actual_path, actual);
        (void)write_png(r.diff_path, diff);
        return ::testing::AssertionFailure()
               << golden.filename() << ": " << r.differing_fraction * 100
               << "% of pixels differ by > " << tol.per_channel << " (allowed "
               << tol.max_differing * 100 << "%), max diff " << r.max_channel_diff << "; actual "
               << r.actual_path << ", diff " << r.diff_path;
    }
    return ::testing::AssertionSuccess();
}

} // namespace penumbra::test
