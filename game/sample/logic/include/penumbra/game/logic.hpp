// The sample game's rules as plain functions over host-owned plain data, behind a table of C
// function pointers, so the same code links statically (the fallback) and builds as a
// hot-reloaded MODULE library (runtime/module/README.md): the host owns GameState (and the
// registry, GL and assets); the logic keeps no state of its own, allocates nothing and holds no
// pointer into the host between calls. Everything it needs from the world arrives through
// GameHost callbacks (the shadow system's light visibility, the terrain height).
//
// All structs are standard-layout, fixed-size and free of pointers except GameHost's, so a state
// survives a reload of the code. Change any layout: bump PENUMBRA_GAME_LOGIC_ABI.
#pragma once

#include <cstdint>

extern "C" {

// Bumped whenever a struct below or the table changes shape or meaning.
#define PENUMBRA_GAME_LOGIC_ABI 1u

struct GameVec3 {
    float x, y, z;
};

enum GamePhase : uint32_t {
    kGamePlaying = 0,
    kGamePaused = 1,
    kGameWon = 2,
    kGameLost = 3,
};

enum : uint32_t { kGameMaxLights = 4, kGameMaxColliders = 64 };

// One orb on its path: centre + (ax cos(w t + p), bob sin(2(w t + p)), az sin(w t + p)).
struct GameLight {
    GameVec3 centre;
    float axis_x, axis_z, bob;
    float omega, phase; // rad/s, rad
    float radius;       // sphere radius: the width of its penumbrae
    float intensity;    // candela, as the renderer's inverse-square falloff uses it
    GameVec3 color;
    GameVec3 position; // written by step() from the time
    float visibility;  // last query at the player, [0, 1]
    float exposure;    // visibility * irradiance at the player
};

// An axis-aligned footprint in xz the player cannot enter.
struct GameCollider {
    float min_x, min_z, max_x, max_z;
};

// Level data (from game_level.json), set once by the host.
struct GameLevel {
    GameVec3 start;
    float start_yaw;
    GameVec3 goal;
    float goal_radius;
    float min_x, min_z, max_x, max_z; // walkable bounds
    uint32_t light_count;             // active lights, 0..kGameMaxLights (the host may change it)
    GameLight lights[kGameMaxLights];
    uint32_t collider_count;
    GameCollider colliders[kGameMaxColliders];
};

struct GameTuning {
    float walk_speed; // m/s
    float run_speed;  // m/s
    float accel;      // 1/s, how fast velocity approaches the wish velocity
    float turn_rate;  // 1/s, how fast the character turns to its heading
    float jump_speed; // m/s
    float gravity;    // m/s^2
    float player_radius;
    float energy_max;
    float burn_rate;     // energy per second per unit of exposure
    float recharge_rate; // energy per second while exposure is below safe_exposure
    float safe_exposure;
    float look_sensitivity; // radians per input unit of look_x/look_y
};

struct GamePlayer {
    GameVec3 position; // feet
    GameVec3 velocity;
    float yaw;   // heading, radians; 0 faces -z
    float speed; // horizontal, m/s (drives the idle/walk/run blend)
    float energy;
    float exposure; // sum of the lights' exposure this step
    uint32_t grounded;
};

struct GameState {
    uint32_t abi_version;
    uint32_t phase; // GamePhase
    uint64_t steps; // fixed steps simulated while playing
    double time;    // seconds of play (lights move with it)
    float camera_yaw, camera_pitch;
    uint32_t restarts;
    float burned; // total energy burned this run (HUD, tests)
    GamePlayer player;
    GameLevel level;
    GameTuning tuning;
};

// One fixed step's input; the host fills it from keyboard/mouse/gamepad or a replay file.
struct GameInput {
    float move_x, move_y;   // strafe right, forward; each in [-1, 1]
    float look_x, look_y;   // camera yaw / pitch deltas (mouse counts * sensitivity)
    uint8_t run, jump;      // held
    uint8_t pause, restart; // pressed this step (edges)
};

// What the logic may ask of the world. `user` is the host's pointer, passed back unchanged.
struct GameHost {
    void* user;
    // Fraction of light `light` (0-based among the active lights) seen at p: 0 umbra, 1 lit.
    float (*light_visibility)(void* user, uint32_t light, GameVec3 p);
    // Terrain height under (x, z).
    float (*ground_height)(void* user, float x, float z);
};

struct GameLogicApi {
    uint32_t abi_version; // PENUMBRA_GAME_LOGIC_ABI of the code that made the table
    uint32_t state_size;  // sizeof(GameState) it was compiled with
    const char* name;
    // Default tuning (call before reset; the host may override fields).
    void (*default_tuning)(GameTuning* tuning);
    // Puts the player on the start with full energy, time 0, phase playing; keeps level and
    // tuning.
    void (*reset)(GameState* state, const GameHost* host);
    // One fixed step of dt seconds.
    void (*step)(GameState* state, const GameInput* input, const GameHost* host, double dt);
    // Orb positions at the state's time (step() calls it; the host may too, e.g. after a reset).
    void (*update_lights)(GameState* state);
    const char* (*phase_name)(uint32_t phase);
};

// The one entry point (a module exports it with C linkage).
const GameLogicApi* penumbra_game_logic_api(void);

} // extern "C"
