// libFuzzer target: the camera-path parser (modules/scene camera_path.hpp) on arbitrary text.
// Errors are fine. An accepted path must keep the header's promises (at least one key, key
// times strictly increasing, sizes and values within CameraPathLimits) and sampling it anywhere,
// also after to_world, must give finite poses and overrides; a violation traps.
#include "fuzz_common.hpp"

#include "penumbra/scene/camera_path.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>

namespace {

using namespace penumbra;
using namespace penumbra::scene;

void require(bool ok) {
    if (!ok) __builtin_trap();
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(glm::quat q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

template <class K>
void check_times(const std::vector<K>& keys, const CameraPathLimits& limits) {
    require(keys.size() <= limits.max_keys);
    for (size_t i = 0; i < keys.size(); ++i) {
        require(std::isfinite(keys[i].time) && keys[i].time >= 0.0 &&
                keys[i].time <= limits.max_time);
        if (i) require(keys[i].time > keys[i - 1].time);
    }
}

void check_sampling(const CameraPath& path) {
    double end = path.keys.back().time;
    const double ts[] = {-1.0, 0.0,       path.keys.front().time, 0.5 * end,
                         end,  end + 1.0, path.duration,          1e9};
    for (double t : ts) {
        CameraPose pose = path.sample(t);
        require(finite(pose.position) && finite(pose.rotation));
        require(!pose.yfov || std::isfinite(*pose.yfov));
        require(std::isfinite(path.animation_rate(t)));
        for (size_t k = 0; k < path.lights.size(); ++k) {
            int light = path.lights[k].light;
            if (auto p = path.light_position(light, t)) require(finite(*p));
            if (auto r = path.light_radius(light, t)) require(std::isfinite(*r));
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    penumbra::fuzz::quiet_logs();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    CameraPathLimits limits;
    limits.max_keys = 4096; // keeps one input's work small; the bound itself is what is tested
    std::string_view text(reinterpret_cast<const char*>(data), size);
    Result<CameraPath> path = parse_camera_path(text, "fuzz.path", limits);
    if (fuzz::verbose())
        std::fprintf(stderr, "parse_camera_path: %s\n", path ? "ok" : path.error().message.c_str());
    if (!path) return 0;
    require(!path->keys.empty());
    require(std::isfinite(path->duration) && path->duration >= 0.0);
    check_times(path->keys, limits);
    for (const CameraKey& k : path->keys) {
        require(finite(k.position) && finite(k.target) && finite(k.rotation));
        require(!k.yfov || std::isfinite(*k.yfov));
    }
    check_times(path->animation_speed, limits);
    require(path->lights.size() <= size_t(limits.max_lights));
    for (const LightTrack& l : path->lights) {
        require(l.light >= 0 && l.light < limits.max_lights);
        check_times(l.position, limits);
        check_times(l.radius, limits);
    }
    for (const PathMark& m : path->marks)
        require(std::isfinite(m.time));
    check_sampling(*path);
    check_sampling(path->to_world(glm::vec3(1.0f, -2.0f, 3.0f), 5.0f));
    return 0;
}
