// Contract checks: programmer errors (a broken precondition, an index out of range that the
// caller promised). They are kept apart from data errors, which travel as Result<T> (error.hpp).
// A failed check calls the installed handler: the default logs and aborts; tests install
// throw_on_contract_violation() so a violation becomes a catchable ContractViolation.
#pragma once

#include <stdexcept>
#include <string>

namespace penumbra {

struct ContractViolation : std::logic_error {
    using std::logic_error::logic_error;
};

using ContractHandler = void (*)(const char* expr, const char* msg, const char* file, int line);

// Installs a handler and returns the previous one.
ContractHandler set_contract_handler(ContractHandler handler);
// The handler tests use: throws ContractViolation with "file:line: check 'expr' failed: msg".
void throw_on_contract_violation(const char* expr, const char* msg, const char* file, int line);

[[noreturn]] void contract_failed(const char* expr, const char* msg, const char* file, int line);

} // namespace penumbra

// Always on (release too): a check is cheap next to silent garbage.
#define PENUMBRA_CHECK(expr, msg)                                                                  \
    do {                                                                                           \
        if (!(expr)) [[unlikely]]                                                                  \
            ::penumbra::contract_failed(#expr, (msg), __FILE__, __LINE__);                         \
    } while (0)

// Debug-only check for hot loops.
#ifdef NDEBUG
#define PENUMBRA_DCHECK(expr, msg)                                                                 \
    do {                                                                                           \
    } while (0)
#else
#define PENUMBRA_DCHECK(expr, msg) PENUMBRA_CHECK(expr, msg)
#endif
