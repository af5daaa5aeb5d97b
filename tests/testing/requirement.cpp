#include "testing/requirement.hpp"

#include <cstdlib>

namespace penumbra::test {

bool in_ci() {
    const char* ci = std::getenv("CI");
    return ci && *ci;
}

std::string missing_in_ci(std::string_view what, std::string_view reason) {
    return "CI is set and " + std::string(what) + " is missing: " + std::string(reason) +
           " (in CI this fails instead of skipping; unset CI to skip)";
}

} // namespace penumbra::test
