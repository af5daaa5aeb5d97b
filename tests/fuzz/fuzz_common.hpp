// Shared bits of the fuzz drivers: silence the per-input logging and make a contract violation
// (PENUMBRA_CHECK: a programmer error, which bad data must never reach) print before it aborts.
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/core/log.hpp"

#include <cstdio>
#include <cstdlib>

namespace penumbra::fuzz {

inline void print_and_abort(const char* expr, const char* msg, const char* file, int line) {
    std::fprintf(stderr, "contract violation %s:%d: %s: %s\n", file, line, expr, msg);
    std::abort();
}

// PENUMBRA_FUZZ_VERBOSE=1 in the environment: print each input's outcome (to check a seed).
inline bool verbose() {
    static const bool on = std::getenv("PENUMBRA_FUZZ_VERBOSE") != nullptr;
    return on;
}

// Warnings for every rejected input would drown libFuzzer's own output (and slow it down).
inline void quiet_logs() {
    if (!verbose()) log::set_level(log::Level::Off);
    set_contract_handler(&print_and_abort);
}

} // namespace penumbra::fuzz
