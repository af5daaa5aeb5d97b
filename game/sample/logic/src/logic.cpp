// The rules of the sample game (see logic.hpp): third-person movement relative to the camera,
// collisions with the props' footprints, terrain following and jumps; the orbs on their paths;
// energy burned by the light that reaches the player and recharged in shadow; win at the goal,
// lose at zero energy; pause and restart. No state outside GameState, no allocation.
#include "penumbra/game/logic.hpp"

#include <algorithm>
#include <cmath>

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kChestHeight = 1.1f;   // where the player "feels" the light
constexpr float kSampleOffset = 0.45f; // out of the body towards the light (see exposure())

float length2(float x, float z) {
    return std::sqrt(x * x + z * z);
}

float wrap_angle(float a) {
    while (a > kPi)
        a -= 2.0f * kPi;
    while (a < -kPi)
        a += 2.0f * kPi;
    return a;
}

void default_tuning(GameTuning* t) {
    t->walk_speed = 2.4f;
    t->run_speed = 5.2f;
    t->accel = 10.0f;
    t->turn_rate = 12.0f;
    t->jump_speed = 4.2f;
    t->gravity = 12.0f;
    t->player_radius = 0.35f;
    t->energy_max = 100.0f;
    t->burn_rate = 7.5f;
    t->recharge_rate = 16.0f;
    t->safe_exposure = 0.4f;
    t->look_sensitivity = 1.0f;
}

void update_lights(GameState* s) {
    GameLevel& L = s->level;
    L.light_count = std::min<uint32_t>(L.light_count, kGameMaxLights);
    for (uint32_t k = 0; k < kGameMaxLights; ++k) {
        GameLight& l = L.lights[k];
        float a = float(double(l.omega) * s->time + double(l.phase));
        l.position = {l.centre.x + l.axis_x * std::cos(a), l.centre.y + l.bob * std::sin(2.0f * a),
                      l.centre.z + l.axis_z * std::sin(a)};
    }
}

void reset(GameState* s, const GameHost* host) {
    s->abi_version = PENUMBRA_GAME_LOGIC_ABI;
    s->phase = kGamePlaying;
    s->steps = 0;
    s->time = 0.0;
    s->burned = 0.0f;
    GamePlayer& p = s->player;
    p.position = s->level.start;
    if (host && host->ground_height)
        p.position.y = host->ground_height(host->user, p.position.x, p.position.z);
    p.velocity = {0.0f, 0.0f, 0.0f};
    p.yaw = s->level.start_yaw;
    p.speed = 0.0f;
    p.energy = s->tuning.energy_max;
    p.exposure = 0.0f;
    p.grounded = 1;
    s->camera_yaw = s->level.start_yaw;
    s->camera_pitch = 0.35f;
    for (GameLight& l : s->level.lights)
        l.visibility = 1.0f, l.exposure = 0.0f;
    update_lights(s);
}

// Pushes a circle at (x, z) out of every collider; removes the velocity into the surface.
void collide(GameState* s, float& x, float& z, float& vx, float& vz) {
    const float r = s->tuning.player_radius;
    const GameLevel& L = s->level;
    for (int pass = 0; pass < 2; ++pass)
        for (uint32_t i = 0; i < std::min<uint32_t>(L.collider_count, kGameMaxColliders); ++i) {
            const GameCollider& c = L.colliders[i];
            float cx = std::clamp(x, c.min_x, c.max_x), cz = std::clamp(z, c.min_z, c.max_z);
            float dx = x - cx, dz = z - cz, d = length2(dx, dz);
            if (d >= r) continue;
            if (d < 1e-6f) { // centre inside the box: leave through the nearest side
                float left = x - c.min_x, right = c.max_x - x, back = z - c.min_z,
                      front = c.max_z - z;
                float m = std::min({left, right, back, front});
                if (m == left)
                    dx = -1, dz = 0, d = 0, x = c.min_x;
                else if (m == right)
                    dx = 1, dz = 0, d = 0, x = c.max_x;
                else if (m == back)
                    dx = 0, dz = -1, d = 0, z = c.min_z;
                else
                    dx = 0, dz = 1, d = 0, z = c.max_z;
                x += dx * r, z += dz * r;
            } else {
                float nx = dx / d, nz = dz / d;
                x = cx + nx * r, z = cz + nz * r;
                dx = nx, dz = nz;
            }
            float into = vx * dx + vz * dz;
            if (into < 0.0f) vx -= into * dx, vz -= into * dz;
        }
    x = std::clamp(x, L.min_x, L.max_x);
    z = std::clamp(z, L.min_z, L.max_z);
}

// How much light reaches the player: per active orb its visibility at a point on the player's
// chest pushed towards the orb (so the character's own closed mesh, which is a caster too, does
// not hide the light from the query: DESIGN says a point inside a closed caster is in umbra),
// times the inverse-square irradiance the renderer shades with. Bright ground means danger.
float exposure(GameState* s, const GameHost* host) {
    GamePlayer& p = s->player;
    float total = 0.0f;
    for (uint32_t k = 0; k < kGameMaxLights; ++k) {
        GameLight& l = s->level.lights[k];
        if (k >= s->level.light_count) {
            l.visibility = 0.0f, l.exposure = 0.0f;
            continue;
        }
        GameVec3 chest{p.position.x, p.position.y + kChestHeight, p.position.z};
        float dx = l.position.x - chest.x, dy = l.position.y - chest.y, dz = l.position.z - chest.z;
        float d2 = dx * dx + dy * dy + dz * dz, d = std::sqrt(d2);
        GameVec3 q = chest;
        if (d > 2.0f * kSampleOffset) {
            q.x += dx / d * kSampleOffset, q.y += dy / d * kSampleOffset,
                q.z += dz / d * kSampleOffset;
        }
        float vis =
            host && host->light_visibility ? host->light_visibility(host->user, k, q) : 1.0f;
        vis = std::isfinite(vis) ? std::clamp(vis, 0.0f, 1.0f) : 1.0f;
        l.visibility = vis;
        l.exposure = vis * l.intensity / std::max(d2, 0.25f);
        total += l.exposure;
    }
    return total;
}

void step(GameState* s, const GameInput* in, const GameHost* host, double dt_d) {
    const float dt = float(dt_d);
    if (in->restart) {
        reset(s, host);
        ++s->restarts;
        return;
    }
    if (in->pause) {
        if (s->phase == kGamePlaying)
            s->phase = kGamePaused;
        else if (s->phase == kGamePaused)
            s->phase = kGamePlaying;
    }
    if (s->phase != kGamePlaying) return;
    const GameTuning& t = s->tuning;
    GamePlayer& p = s->player;

    // Camera: mouse/stick look.
    s->camera_yaw = wrap_angle(s->camera_yaw - in->look_x * t.look_sensitivity);
    s->camera_pitch = std::clamp(s->camera_pitch + in->look_y * t.look_sensitivity, -0.25f, 1.2f);

    // Wish velocity relative to the camera's heading (yaw 0 faces -z).
    float mx = std::clamp(in->move_x, -1.0f, 1.0f), my = std::clamp(in->move_y, -1.0f, 1.0f);
    float m = length2(mx, my);
    if (m > 1.0f) mx /= m, my /= m, m = 1.0f;
    float sy = std::sin(s->camera_yaw), cy = std::cos(s->camera_yaw);
    float wx = cy * mx - sy * my, wz = -sy * mx - cy * my;
    float target = in->run ? t.run_speed : t.walk_speed;
    float blend = std::min(1.0f, t.accel * dt);
    p.velocity.x += (wx * target - p.velocity.x) * blend;
    p.velocity.z += (wz * target - p.velocity.z) * blend;
    if (m > 0.1f) {
        float heading = std::atan2(-wx, -wz);
        p.yaw = wrap_angle(p.yaw + wrap_angle(heading - p.yaw) * std::min(1.0f, t.turn_rate * dt));
    }

    float x = p.position.x + p.velocity.x * dt, z = p.position.z + p.velocity.z * dt;
    collide(s, x, z, p.velocity.x, p.velocity.z);
    p.position.x = x, p.position.z = z;

    // Vertical: terrain following (snap down small steps), jumps, gravity.
    float ground = host && host->ground_height ? host->ground_height(host->user, x, z) : 0.0f;
    if (p.grounded && in->jump) p.velocity.y = t.jump_speed, p.grounded = 0;
    if (p.grounded && p.position.y - ground < 0.4f) {
        p.position.y = ground;
        p.velocity.y = 0.0f;
    } else {
        p.velocity.y -= t.gravity * dt;
        p.position.y += p.velocity.y * dt;
        p.grounded = 0;
        if (p.position.y <= ground) p.position.y = ground, p.velocity.y = 0.0f, p.grounded = 1;
    }
    p.speed = length2(p.velocity.x, p.velocity.z);

    s->time += dt_d;
    ++s->steps;
    update_lights(s);

    // Energy: light burns, shadow heals.
    p.exposure = exposure(s, host);
    float burn = t.burn_rate * p.exposure * dt;
    p.energy -= burn;
    s->burned += burn;
    if (p.exposure < t.safe_exposure) p.energy += t.recharge_rate * dt;
    p.energy = std::min(p.energy, t.energy_max);

    float gx = p.position.x - s->level.goal.x, gz = p.position.z - s->level.goal.z;
    if (p.energy <= 0.0f) {
        p.energy = 0.0f;
        s->phase = kGameLost;
    } else if (length2(gx, gz) < s->level.goal_radius) {
        s->phase = kGameWon;
    }
}

const char* phase_name(uint32_t phase) {
    switch (phase) {
    case kGamePlaying:
        return "playing";
    case kGamePaused:
        return "paused";
    case kGameWon:
        return "won";
    case kGameLost:
        return "lost";
    default:
        return "unknown";
    }
}

const GameLogicApi kApi = {PENUMBRA_GAME_LOGIC_ABI,
                           uint32_t(sizeof(GameState)),
                           "penumbra-game-logic",
                           default_tuning,
                           reset,
                           step,
                           update_lights,
                           phase_name};

} // namespace

extern "C" const GameLogicApi* penumbra_game_logic_api(void) {
    return &kApi;
}
