// Contract-violation handling: log then abort by default, throw when tests ask for it.
#include "penumbra/core/check.hpp"

#include "penumbra/core/log.hpp"

#include <atomic>
#include <cstdlib>

namespace penumbra {
namespace {

void abort_handler(const char* expr, const char* msg, const char* file, int line) {
    log::error("check", "{}:{}: check '{}' failed: {}", file, line, expr, msg);
    std::abort();
}

std::atomic<ContractHandler> g_handler{&abort_handler};

} // namespace

ContractHandler set_contract_handler(ContractHandler handler) {
    return g_handler.exchange(handler ? handler : &abort_handler);
}

void throw_on_contract_violation(const char* expr, const char* msg, const char* file, int line) {
    throw ContractViolation(fmt::format("{}:{}: check '{}' failed: {}", file, line, expr, msg));
}

void contract_failed(const char* expr, const char* msg, const char* file, int line) {
    g_handler.load()(expr, msg, file, line);
    std::abort(); // a handler that returns still must not continue past a broken contract
}

} // namespace penumbra
