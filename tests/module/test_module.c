/* The test module, built several times from this one file (tests/module/CMakeLists.txt):
 * TEST_MODULE_VERSION 1 and 2 differ in behaviour (the counter's step); TEST_MODULE_BROKEN picks
 * a way to be broken: 1 crash on probation, 2 wrong ABI version, 3 no entry point, 4 state layout
 * changed (on_load refuses), 5 a system in a phase the host does not have, 6 an undefined symbol
 * (dlopen with RTLD_NOW fails).
 * TEST_MODULE_STICKY adds a STB_GNU_UNIQUE symbol (built without -fno-gnu-unique), which keeps the
 * library mapped after dlclose. Plain C: the ABI is C, and a module needs nothing more. */
#include "penumbra/module/module_api.h"
#include "test_module_state.h"

#include <stddef.h>

#ifndef TEST_MODULE_VERSION
#define TEST_MODULE_VERSION 1
#endif
#ifndef TEST_MODULE_BROKEN
#define TEST_MODULE_BROKEN 0
#endif

static TestCounterState* counter_state(PenumbraModuleContext* ctx, const PenumbraHostApi* host) {
#if TEST_MODULE_BROKEN == 4
    /* A new field appended without telling the host: the block no longer matches. */
    return (TestCounterState*)host->state(ctx, TEST_COUNTER_BLOCK, sizeof(TestCounterState) + 8);
#else
    return (TestCounterState*)host->state(ctx, TEST_COUNTER_BLOCK, sizeof(TestCounterState));
#endif
}

#if TEST_MODULE_STICKY
extern int sticky_counter(void);
#endif
#if TEST_MODULE_BROKEN == 6
extern int penumbra_test_no_such_function(void); /* defined nowhere */
#endif

static void simulate(PenumbraModuleContext* ctx, const PenumbraHostApi* host, double dt) {
    (void)dt;
    TestCounterState* s = counter_state(ctx, host);
#if TEST_MODULE_BROKEN == 1
    /* Module globals start afresh with every load (a new copy of the library): this counts the
     * calls of this load only. */
    static int32_t calls = 0;
    if (++calls > s->crash_after) {
        /* Scribble on host state first: the host must restore it from its snapshot. */
        s->counter = -999;
        /* Non-null and aligned, so sanitizers let it through to the hardware; read through a
         * volatile so the compiler cannot see the constant. */
        volatile uintptr_t address = 16;
        *(volatile int*)address = 1;
    }
#endif
#if TEST_MODULE_STICKY
    s->counter += sticky_counter();
#endif
#if TEST_MODULE_BROKEN == 6
    s->counter += penumbra_test_no_such_function();
#endif
    s->counter += TEST_MODULE_VERSION == 2 ? 10 : 1;
    s->version = TEST_MODULE_VERSION;
    s->steps += 1;
}

static void frame(PenumbraModuleContext* ctx, const PenumbraHostApi* host, double dt) {
    (void)dt;
    counter_state(ctx, host)->frames += 1;
}

static int on_load(PenumbraModuleContext* ctx, const PenumbraHostApi* host) {
    TestCounterState* s = counter_state(ctx, host);
    if (s == NULL) {
        host->log(ctx, PENUMBRA_LOG_ERROR, "state block " TEST_COUNTER_BLOCK " has another layout");
        return 1;
    }
    s->loads += 1;
    return 0;
}

static void on_unload(PenumbraModuleContext* ctx, const PenumbraHostApi* host) {
    counter_state(ctx, host)->unloads += 1;
}

static const char* const kAfterInput[] = {"test.input", NULL};

static const PenumbraSystemDesc kSystems[] = {
#if TEST_MODULE_BROKEN == 5
    {"test.simulate", "no-such-phase", kAfterInput, NULL, simulate},
#else
    {"test.simulate", "simulate", kAfterInput, NULL, simulate},
#endif
    {"test.frame", "frame", NULL, NULL, frame},
};

static const PenumbraModuleApi kApi = {
#if TEST_MODULE_BROKEN == 2
    999u,
#else
    PENUMBRA_MODULE_ABI_VERSION,
#endif
    TEST_MODULE_VERSION,
    "test",
    kSystems,
    sizeof kSystems / sizeof kSystems[0],
    on_load,
    on_unload,
};

#if TEST_MODULE_BROKEN == 3
/* Exported under the wrong name. */
PENUMBRA_MODULE_EXPORT const PenumbraModuleApi* penumbra_module_entry_v0(void) {
    return &kApi;
}
#else
PENUMBRA_MODULE_EXPORT const PenumbraModuleApi* PENUMBRA_MODULE_ENTRY(void) {
    return &kApi;
}
#endif
