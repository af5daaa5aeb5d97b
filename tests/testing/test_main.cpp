// gtest main for every Penumbra test binary: contract violations throw (so a test can expect
// them), and warnings are quiet unless PENUMBRA_TEST_VERBOSE is set.
#include "penumbra/core/check.hpp"
#include "penumbra/core/log.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    penumbra::set_contract_handler(&penumbra::throw_on_contract_violation);
    if (!std::getenv("PENUMBRA_TEST_VERBOSE"))
        penumbra::log::set_level(penumbra::log::Level::Error);
    return RUN_ALL_TESTS();
}
