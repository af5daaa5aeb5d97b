// The shadow module's adapter to the ECS: it gathers this frame's casters (every WorldGeometry
// with casts_shadows, its mesh adjacency cached and rebuilt when the topology changes) and runs
// the one CPU shadow pipeline (frame.hpp) over them for the frame's lights. The result is one
// FrameShadows of GPU-ready arrays that the LI passes upload as they are, and the CPU point
// query the game's rules read. No GL here.
#pragma once

#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/lights.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

namespace penumbra::shadow {

class ShadowSystem {
public:
    ShadowSystem();
    ~ShadowSystem();

    // Rebuilds this frame's wedges (and volumes) for `lights`, seen from `eye`. `near_radius` is
    // the distance from the eye to the near plane's corners (scene::near_radius).
    void update(ecs::Registry& reg, JobSystem& jobs, std::span<const scene::FrameLight> lights,
                glm::vec3 eye, float near_radius);

    const FrameShadows& frame() const { return frame_.merged; }
    const ShadowFrame& shadow_frame() const { return frame_; }
    const ShadowTimings& timings() const { return frame_.timings; }
    BuildSettings& settings() { return settings_; }
    const BuildSettings& settings() const { return settings_; }
    // How the LI passes and the point query evaluate the wedges.
    LiSettings& li() { return li_; }
    const LiSettings& li() const { return li_; }

    // The fraction of light `light` (index into this frame's lights) that point p sees, from
    // this frame's wedges and facing (or, when the exact method's edges are built, its model:
    // exact.hpp): the CPU query the game uses (umbra 0, lit 1).
    float visibility(size_t light, glm::vec3 p) const;

private:
    struct Caster;
    void gather_casters(ecs::Registry& reg, glm::vec3 eye);

    std::unordered_map<ecs::Entity, std::unique_ptr<Caster>> casters_;
    std::vector<ShadowCaster> active_; // this frame's casters, views of casters_
    std::vector<ShadowLight> lights_;
    BuildSettings settings_;
    BuildSettings frame_settings_; // settings_ with this frame's receivers box
    LiSettings li_;
    ShadowFrame frame_;
};

} // namespace penumbra::shadow
