/* The module ABI: what a hot-reloadable Penumbra module (a CMake MODULE library built with
 * -fno-gnu-unique, see penumbra_module() in runtime/module/CMakeLists.txt) exports, in plain C so
 * the boundary does not depend on the C++ standard library's layout or on name mangling.
 *
 * A module exports one function, PENUMBRA_MODULE_ENTRY, returning a pointer to a static table
 * whose first member is the ABI version. The host owns every piece of state: it hands the module
 * named, host-allocated plain-data blocks (state()) and calls the module's systems from its ECS
 * scheduler. A module keeps nothing of its own between calls (its globals are reset by a reload)
 * and must never store pointers into its own code or data in host state: after a reload the old
 * library is unmapped and such pointers would dangle.
 *
 * Any table with a uint32_t ABI version as its first member can be reloaded by
 * penumbra::module::Reloader (reloader.hpp); this header is the table the ECS-facing ModuleHost
 * (module_host.hpp) speaks. Bump PENUMBRA_MODULE_ABI_VERSION whenever a struct here changes.
 */
#ifndef PENUMBRA_MODULE_API_H
#define PENUMBRA_MODULE_API_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PENUMBRA_MODULE_ABI_VERSION 1u
#define PENUMBRA_MODULE_ENTRY penumbra_module_entry
#define PENUMBRA_MODULE_ENTRY_NAME "penumbra_module_entry"

#if defined(__GNUC__)
#define PENUMBRA_MODULE_EXPORT __attribute__((visibility("default")))
#else
#define PENUMBRA_MODULE_EXPORT
#endif

/* Opaque: the host's side of one loaded module. */
typedef struct PenumbraModuleContext PenumbraModuleContext;

enum PenumbraLogLevel {
    PENUMBRA_LOG_DEBUG = 1,
    PENUMBRA_LOG_INFO = 2,
    PENUMBRA_LOG_WARN = 3,
    PENUMBRA_LOG_ERROR = 4
};

/* Services the host offers; valid for the duration of the call that received it. */
typedef struct PenumbraHostApi {
    uint32_t abi_version; /* PENUMBRA_MODULE_ABI_VERSION of the host */
    /* A host-owned block of `size` bytes (16-byte aligned, zeroed when first created) that
     * survives reloads. NULL when a block of that name exists with another size (the state
     * layout changed: the module must refuse to load, see on_load). */
    void* (*state)(PenumbraModuleContext* ctx, const char* name, uint64_t size);
    /* Writes a record to the host log, channel "module.<module name>". */
    void (*log)(PenumbraModuleContext* ctx, int level, const char* message);
} PenumbraHostApi;

typedef void (*PenumbraSystemFn)(PenumbraModuleContext* ctx, const PenumbraHostApi* host,
                                 double dt);

/* One ECS system. Strings are copied by the host when the module is attached. */
typedef struct PenumbraSystemDesc {
    const char* name;          /* unique among all systems of the scheduler */
    const char* phase;         /* e.g. "simulate" (App's fixed schedule) or "frame" */
    const char* const* after;  /* NULL-terminated list of system names, or NULL */
    const char* const* before; /* NULL-terminated list of system names, or NULL */
    PenumbraSystemFn run;
} PenumbraSystemDesc;

typedef struct PenumbraModuleApi {
    uint32_t abi_version;    /* must be PENUMBRA_MODULE_ABI_VERSION: checked before anything */
    uint32_t module_version; /* the module's own revision, for logs and tests */
    const char* name;        /* short identifier, e.g. "game_logic" */
    const PenumbraSystemDesc* systems;
    uint32_t system_count;
    /* Optional (NULL): called after the systems are registered. Non-zero refuses the load (for
     * instance because state() returned NULL); the host then rolls back. */
    int (*on_load)(PenumbraModuleContext* ctx, const PenumbraHostApi* host);
    /* Optional (NULL): called before the systems are removed and the library is closed. */
    void (*on_unload)(PenumbraModuleContext* ctx, const PenumbraHostApi* host);
} PenumbraModuleApi;

typedef const PenumbraModuleApi* (*PenumbraModuleEntryFn)(void);

#ifdef __cplusplus
}
#endif

#endif /* PENUMBRA_MODULE_API_H */
