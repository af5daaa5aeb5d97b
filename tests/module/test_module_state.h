/* The state block the test modules share with the test host ("test.counter"). Plain data, owned
 * by the host; every version of the test module reads and writes it. */
#ifndef PENUMBRA_TEST_MODULE_STATE_H
#define PENUMBRA_TEST_MODULE_STATE_H

#include <stdint.h>

typedef struct TestCounterState {
    int64_t counter;     /* += step each simulate step: 1 in version 1, 10 in version 2 */
    int32_t version;     /* module_version of the last module that stepped */
    int32_t steps;       /* simulate calls, all versions */
    int32_t frames;      /* frame-phase calls, all versions */
    int32_t loads;       /* on_load calls */
    int32_t unloads;     /* on_unload calls */
    int32_t crash_after; /* the crashing module faults in its call number crash_after + 1 */
} TestCounterState;

#define TEST_COUNTER_BLOCK "test.counter"

#endif
