// Golden-image comparison for rendering tests. A golden is a PNG under tests/<module>/golden/.
// On mismatch the actual image and a diff heat-map are written to
// <build>/test-output/<name>.{actual,diff}.png and the failure message says where.
// Accept new goldens with PENUMBRA_ACCEPT_GOLDENS=1 (scripts/accept-goldens): the actual image
// is then written over the golden and the test passes.
#pragma once

#include "penumbra/core/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace penumbra::test {

struct GoldenTolerance {
    int per_channel = 8;          // a pixel differs when any channel differs by more than this
    double max_differing = 0.005; // fraction of pixels allowed to differ
};

struct GoldenResult {
    double differing_fraction = 0.0;
    int max_channel_diff = 0;
    std::filesystem::path actual_path, diff_path;
};

// Compares `actual` with golden `golden_path` (absolute, or relative to the source tree).
::testing::AssertionResult matches_golden(const Image8& actual,
                                          const std::filesystem::path& golden_path,
                                          GoldenTolerance tol = {}, GoldenResult* result = nullptr);

} // namespace penumbra::test
