// Runs a call into freshly loaded module code so that a hardware fault in it (SIGSEGV, SIGBUS,
// SIGFPE, SIGILL) or an abort() (failed assert) returns to the caller instead of killing the
// game: sigsetjmp before the call, siglongjmp out of the signal handler. Used only for a new
// module's first frames (its probation, see reloader.hpp; why a guard: runtime/module/README.md).
//
// What this does and does not make safe: the frames between the fault and the guard are
// abandoned (no destructors run); the caller restores its own state from a snapshot taken before
// the call. A fault while the module held a lock (inside malloc, say) could still deadlock later;
// a module that corrupts host memory before faulting is not undone; infinite loops, _exit and
// sanitizer reports are not caught. The handlers are installed only while a guarded call runs;
// faults on other threads, or outside a guarded call, go to whatever handler was installed before
// (default: the process dies). The handlers run on an alternate signal stack, so a stack overflow
// in the module is caught too.
#pragma once

#include <string>
#include <type_traits>

namespace penumbra::module {

struct Fault {
    int signal = 0;           // 0: no fault
    void* address = nullptr;  // si_addr of the faulting access
    std::string what() const; // "SIGSEGV at 0x10"
};

// Calls fn(arg) with the guard armed on this thread; returns the fault (signal 0 when none).
// Nested guarded calls are allowed (the innermost one catches).
Fault guarded_call(void (*fn)(void*), void* arg);

template <class F>
Fault guarded(F&& f) {
    using Fn = std::remove_reference_t<F>;
    return guarded_call([](void* p) { (*static_cast<Fn*>(p))(); }, &f);
}

} // namespace penumbra::module
