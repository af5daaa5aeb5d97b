// Camera paths for scripted flythroughs: a small line-based text format (content/paths/*.path),
// its parser and the interpolation. Pure: no GL, no ECS. The parser takes untrusted text (it is
// fuzzed): every malformed input is a Result error naming the file, the line and what is wrong,
// never a crash, and sizes are bounded by CameraPathLimits.
//
// Format (one directive per line, '#' starts a comment, tokens separated by blanks):
//
//   penumbra-path 1                        first directive: format version
//   interpolation catmull-rom|linear       optional; catmull-rom by default
//   duration SECONDS                       optional; the last key's time by default
//   space world|bounds                     optional; world by default. In bounds space every
//                                          position and target is in units of the scene's
//                                          bounding sphere (centre + radius * p), so one path
//                                          fits every scene (CameraPath::to_world)
//   key T position X Y Z target X Y Z [fov DEG]
//   key T position X Y Z rotation X Y Z W [fov DEG]   (unit quaternion, glTF order)
//   light K T [position X Y Z] [radius R]  light K's track (K from 0, file order)
//   animation T SPEED                      animation playback rate track (1 = normal)
//   mark T [LABEL...]                      a time to take a thumbnail at
//
// All keys of a path use the same orientation kind (all target or all rotation). Key times are
// strictly increasing from 0 or later; a path with one key is a still camera.
#pragma once

#include "penumbra/core/error.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::scene {

enum class PathInterpolation { CatmullRom, Linear };
enum class PathOrientation { Target, Rotation };
enum class PathSpace { World, Bounds };

struct CameraKey {
    double time = 0.0;
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f}; // PathOrientation::Target
    glm::quat rotation{1, 0, 0, 0};      // PathOrientation::Rotation
    std::optional<float> yfov;           // radians; absent: the scene camera's
};

struct Vec3Key {
    double time = 0.0;
    glm::vec3 value{0.0f};
};
struct ScalarKey {
    double time = 0.0;
    float value = 0.0f;
};

struct LightTrack {
    int light = 0; // index in the scene's light order
    std::vector<Vec3Key> position;
    std::vector<ScalarKey> radius;
};

struct PathMark {
    double time = 0.0;
    std::string label;
};

// A sampled camera: where it is and how it is turned (camera looks down its local -Z, +Y up).
struct CameraPose {
    glm::vec3 position{0.0f};
    glm::quat rotation{1, 0, 0, 0};
    std::optional<float> yfov;
    glm::mat4 world() const; // the camera node's world matrix (scene::make_view's input)
};

struct CameraPathLimits {
    size_t max_bytes = size_t(4) << 20;
    size_t max_keys = 100000; // per track
    int max_lights = 8;
    double max_time = 1.0e6; // seconds
    float max_coordinate = 1.0e7f;
};

struct CameraPath {
    std::string source; // file name, for messages
    PathInterpolation interpolation = PathInterpolation::CatmullRom;
    PathOrientation orientation = PathOrientation::Target;
    PathSpace space = PathSpace::World;
    double duration = 0.0;
    std::vector<CameraKey> keys; // at least one, times strictly increasing
    std::vector<LightTrack> lights;
    std::vector<ScalarKey> animation_speed; // empty: speed 1
    std::vector<PathMark> marks;

    // Times outside [first key, last key] clamp to the ends.
    CameraPose sample(double t) const;
    // Light k's overrides at time t (nullopt: the track does not drive that quantity).
    std::optional<glm::vec3> light_position(int light, double t) const;
    std::optional<float> light_radius(int light, double t) const;
    float animation_rate(double t) const; // 1 when there is no animation track

    // A bounds-space path mapped into world space for a scene whose bounding sphere is
    // (center, radius): positions, targets and light positions scaled and moved, light radii
    // scaled. A world-space path is returned unchanged.
    CameraPath to_world(glm::vec3 center, float radius) const;
};

Result<CameraPath> parse_camera_path(std::string_view text, std::string_view file_name,
                                     const CameraPathLimits& limits = {});
Result<CameraPath> load_camera_path(const std::filesystem::path& file,
                                    const CameraPathLimits& limits = {});

// Interpolation primitives (exposed for tests). Keys must be non-empty with increasing times.
// Catmull-Rom here is the non-uniform cubic Hermite form: the tangent at key i is the finite
// difference (p[i+1] - p[i-1]) / (t[i+1] - t[i-1]) (one-sided at the ends), so the curve passes
// through every key, is C1 in time and reproduces linear motion exactly.
glm::vec3 interpolate(const std::vector<Vec3Key>& keys, double t, PathInterpolation mode);
float interpolate(const std::vector<ScalarKey>& keys, double t, PathInterpolation mode);

} // namespace penumbra::scene
