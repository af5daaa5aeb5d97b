// sigsetjmp/siglongjmp guard. The handlers are installed while at least one guarded call runs
// (any thread) and the previous ones restored after, so the rest of the program keeps its own
// (sanitizers', debuggers') fault handling. A fault that is not ours is passed on to them.
#include "penumbra/module/crash_guard.hpp"

#include <fmt/format.h>

#include <array>
#include <csetjmp>
#include <csignal>
#include <memory>
#include <mutex>

namespace penumbra::module {
namespace {

// SIGABRT too: a failed assert() in module code is the commonest crash of a fresh build.
constexpr std::array<int, 5> kSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

struct Armed {
    sigjmp_buf env;
    Fault fault;
    Armed* outer = nullptr;
};

thread_local Armed* t_armed = nullptr;

std::mutex g_mutex;
int g_installed = 0; // guarded calls in flight, all threads
std::array<struct sigaction, kSignals.size()> g_previous{};

size_t slot_of(int sig) {
    for (size_t i = 0; i < kSignals.size(); ++i)
        if (kSignals[i] == sig) return i;
    return 0;
}

// Not a guarded fault: behave as if we had never been installed.
void pass_on(int sig, siginfo_t* info, void* uctx) {
    const struct sigaction& prev = g_previous[slot_of(sig)];
    if ((prev.sa_flags & SA_SIGINFO) && prev.sa_sigaction != nullptr) {
        prev.sa_sigaction(sig, info, uctx);
        return;
    }
    if (prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN && prev.sa_handler != nullptr) {
        prev.sa_handler(sig);
        return;
    }
    // Default action: reinstate it and return; the faulting instruction runs again and the
    // kernel delivers the signal with its default disposition (core dump).
    signal(sig, SIG_DFL);
}

void on_fault(int sig, siginfo_t* info, void* uctx) {
    Armed* a = t_armed;
    if (a == nullptr) {
        pass_on(sig, info, uctx);
        return;
    }
    a->fault.signal = sig;
    a->fault.address = info ? info->si_addr : nullptr;
    t_armed = a->outer;
    siglongjmp(a->env, 1);
}

struct Handlers {
    Handlers() {
        std::lock_guard lock(g_mutex);
        if (g_installed++ > 0) return;
        struct sigaction sa {};
        sa.sa_sigaction = on_fault;
        sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
        sigemptyset(&sa.sa_mask);
        for (size_t i = 0; i < kSignals.size(); ++i)
            sigaction(kSignals[i], &sa, &g_previous[i]);
    }
    ~Handlers() {
        std::lock_guard lock(g_mutex);
        if (--g_installed > 0) return;
        for (size_t i = 0; i < kSignals.size(); ++i)
            sigaction(kSignals[i], &g_previous[i], nullptr);
    }
};

// An alternate signal stack for this thread while the guard is armed (a stack overflow in the
// module leaves no stack for the handler otherwise).
struct AltStack {
    static constexpr size_t kSize = 64 * 1024;
    AltStack() {
        thread_local std::unique_ptr<char[]> memory;
        if (!memory) memory = std::make_unique<char[]>(kSize);
        stack_t mine{};
        mine.ss_sp = memory.get();
        mine.ss_size = kSize;
        installed = sigaltstack(&mine, &previous) == 0;
    }
    ~AltStack() {
        if (installed) sigaltstack(&previous, nullptr);
    }
    stack_t previous{};
    bool installed = false;
};

} // namespace

std::string Fault::what() const {
    if (signal == 0) return "no fault";
    const char* name = signal == SIGSEGV   ? "SIGSEGV"
                       : signal == SIGBUS  ? "SIGBUS"
                       : signal == SIGFPE  ? "SIGFPE"
                       : signal == SIGILL  ? "SIGILL"
                       : signal == SIGABRT ? "SIGABRT"
                                           : "signal";
    return fmt::format("{} at {}", name, address);
}

Fault guarded_call(void (*fn)(void*), void* arg) {
    const Handlers handlers;
    const AltStack alt;
    Armed armed;
    armed.outer = t_armed;
    if (sigsetjmp(armed.env, 1) == 0) {
        t_armed = &armed;
        fn(arg);
        t_armed = armed.outer;
        return Fault{};
    }
    // Arrived through siglongjmp: the handler already popped this level.
    return armed.fault;
}

} // namespace penumbra::module
