// The crash guard: faults in guarded calls come back as values; nothing else changes.
#include "penumbra/module/crash_guard.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <thread>

namespace penumbra::test {
namespace {

// Non-null and aligned, so sanitizers pass the store on to the hardware.
void write_low_address(void*) {
    volatile uintptr_t address = 16; // volatile: the compiler must not see the constant
    *reinterpret_cast<volatile int*>(address) = 1;
}

TEST(CrashGuard, ReturnsNoFaultForANormalCall) {
    int x = 0;
    const module::Fault f = module::guarded([&] { x = 7; });
    EXPECT_EQ(f.signal, 0);
    EXPECT_EQ(x, 7);
}

TEST(CrashGuard, CatchesASegfault) {
    const module::Fault f = module::guarded_call(&write_low_address, nullptr);
    EXPECT_EQ(f.signal, SIGSEGV);
    EXPECT_EQ(f.address, reinterpret_cast<void*>(uintptr_t(16)));
    EXPECT_EQ(f.what(), "SIGSEGV at 0x10");
}

TEST(CrashGuard, CatchesIntegerDivisionByZero) {
#ifdef __SANITIZE_ADDRESS__
    GTEST_SKIP() << "UBSan (built with ASan here) reports the division before the CPU traps";
#endif
    volatile int zero = 0;
    volatile int numerator = 7; // volatile both: GCC turns 1/x into compares, without a division
    volatile int out = 0;
    const module::Fault f = module::guarded([&] { out = numerator / zero; });
    EXPECT_EQ(f.signal, SIGFPE);
}

TEST(CrashGuard, CatchesAbort) {
    const module::Fault f = module::guarded([] { std::abort(); });
    EXPECT_EQ(f.signal, SIGABRT);
    EXPECT_EQ(f.what().substr(0, 7), "SIGABRT");
}

TEST(CrashGuard, RepeatedFaultsAreEachCaught) {
    for (int i = 0; i < 100; ++i)
        ASSERT_EQ(module::guarded_call(&write_low_address, nullptr).signal, SIGSEGV) << i;
}

TEST(CrashGuard, NestedGuardsCatchInTheInnermost) {
    module::Fault inner;
    int after = 0;
    const module::Fault outer = module::guarded([&] {
        inner = module::guarded_call(&write_low_address, nullptr);
        after = 1; // the outer call goes on normally
    });
    EXPECT_EQ(inner.signal, SIGSEGV);
    EXPECT_EQ(outer.signal, 0);
    EXPECT_EQ(after, 1);
}

TEST(CrashGuard, WorksOnAnotherThread) {
    module::Fault f;
    std::thread t([&] { f = module::guarded_call(&write_low_address, nullptr); });
    t.join();
    EXPECT_EQ(f.signal, SIGSEGV);
}

TEST(CrashGuard, RestoresThePreviousHandlers) {
    struct sigaction before {};
    sigaction(SIGSEGV, nullptr, &before);
    (void)module::guarded_call(&write_low_address, nullptr);
    struct sigaction after {};
    sigaction(SIGSEGV, nullptr, &after);
    EXPECT_EQ(reinterpret_cast<void*>(before.sa_sigaction),
              reinterpret_cast<void*>(after.sa_sigaction));
    // glibc adds SA_RESTORER to whatever it installs; the rest must be as before.
    constexpr int kRestorer = 0x04000000;
    EXPECT_EQ(before.sa_flags & ~kRestorer, after.sa_flags & ~kRestorer);
}

// A fault outside any guarded call, while another thread holds a guard, is not swallowed: it
// reaches the previous (default) handler and kills the process.
TEST(CrashGuardDeathTest, UnguardedFaultOnAnotherThreadStillKills) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            module::guarded([] {
                std::thread t([] { write_low_address(nullptr); });
                t.join();
            });
        },
        "");
}

} // namespace
} // namespace penumbra::test
