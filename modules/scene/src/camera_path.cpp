// Camera path parsing (untrusted text: bounded, every error names file, line and problem) and
// sampling (non-uniform Catmull-Rom / linear; orientation from a look-at target or slerped
// quaternions).
#include "penumbra/scene/camera_path.hpp"

#include "penumbra/core/file.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace penumbra::scene {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// One line's tokens with a cursor; every read reports what it expected on failure.
class LineReader {
public:
    LineReader(std::string_view file, size_t line, std::string_view text,
               const CameraPathLimits& limits)
        : file_(file), line_(line), limits_(limits) {
        size_t i = 0;
        while (i < text.size()) {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r'))
                ++i;
            size_t j = i;
            while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != '\r')
                ++j;
            if (j > i) tokens_.push_back(text.substr(i, j - i));
            i = j;
        }
    }

    bool done() const { return pos_ >= tokens_.size(); }
    std::string_view peek() const { return done() ? std::string_view{} : tokens_[pos_]; }
    std::string_view next() { return done() ? std::string_view{} : tokens_[pos_++]; }
    std::string rest() {
        std::string s;
        while (!done()) {
            if (!s.empty()) s += ' ';
            s += next();
        }
        return s;
    }

    template <class... Args>
    Error error(fmt::format_string<Args...> f, Args&&... a) const {
        return Error{Errc::ParseError, fmt::format("{}:{}: {}", file_, line_,
                                                   fmt::format(f, std::forward<Args>(a)...))};
    }

    Result<double> number(std::string_view what) {
        if (done()) return error("{}: expected a number, found the end of the line", what);
        std::string_view tok = next();
        double v = 0.0;
        const char* first = tok.data();
        if (!tok.empty() && tok[0] == '+') ++first; // from_chars rejects a leading '+'
        auto [ptr, ec] = std::from_chars(first, tok.data() + tok.size(), v);
        if (ec != std::errc{} || ptr != tok.data() + tok.size())
            return error("{}: '{}' is not a number", what, tok);
        if (!std::isfinite(v)) return error("{}: '{}' is not finite", what, tok);
        return v;
    }
    Result<float> coordinate(std::string_view what) {
        auto v = number(what);
        if (!v) return v.error();
        if (std::abs(*v) > limits_.max_coordinate)
            return error("{}: {} is out of range (|value| <= {})", what, *v,
                         limits_.max_coordinate);
        return float(*v);
    }
    Result<glm::vec3> vec3(std::string_view what) {
        glm::vec3 p(0.0f);
        for (int i = 0; i < 3; ++i) {
            auto c = coordinate(what);
            if (!c) return c.error();
            p[i] = *c;
        }
        return p;
    }
    Result<double> time(std::string_view what) {
        auto t = number(what);
        if (!t) return t;
        if (*t < 0.0 || *t > limits_.max_time)
            return error("{}: time {} is outside [0, {}]", what, *t, limits_.max_time);
        return t;
    }
    Result<int> integer(std::string_view what, int lo, int hi) {
        if (done()) return error("{}: expected an integer, found the end of the line", what);
        std::string_view tok = next();
        int v = 0;
        auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        if (ec != std::errc{} || ptr != tok.data() + tok.size())
            return error("{}: '{}' is not an integer", what, tok);
        if (v < lo || v > hi) return error("{}: {} is outside [{}, {}]", what, v, lo, hi);
        return v;
    }
    Status expect_end(std::string_view directive) {
        if (!done()) return error("{}: unexpected '{}' at the end of the line", directive, peek());
        return {};
    }

private:
    std::string_view file_;
    size_t line_;
    const CameraPathLimits& limits_;
    std::vector<std::string_view> tokens_;
    size_t pos_ = 0;
};

template <class Key>
Status check_increasing(const std::vector<Key>& keys, double t, LineReader& r,
                        std::string_view what) {
    if (!keys.empty() && t <= keys.back().time)
        return r.error("{}: time {} is not after the previous key's {} (keys must be in "
                       "strictly increasing time order)",
                       what, t, keys.back().time);
    return {};
}

Status parse_key(LineReader& r, CameraPath& path, bool& orientation_set,
                 const CameraPathLimits& limits) {
    if (path.keys.size() >= limits.max_keys)
        return r.error("key: more than {} keys", limits.max_keys);
    CameraKey k;
    auto t = r.time("key time");
    if (!t) return t.error();
    k.time = *t;
    if (auto s = check_increasing(path.keys, k.time, r, "key"); !s) return s;
    bool have_position = false, have_orientation = false;
    while (!r.done()) {
        std::string_view field = r.next();
        if (field == "position") {
            if (have_position) return r.error("key: 'position' given twice");
            auto p = r.vec3("key position");
            if (!p) return p.error();
            k.position = *p;
            have_position = true;
        } else if (field == "target" || field == "rotation") {
            if (have_orientation) return r.error("key: give one of 'target' or 'rotation', once");
            PathOrientation kind =
                field == "target" ? PathOrientation::Target : PathOrientation::Rotation;
            if (orientation_set && kind != path.orientation)
                return r.error("key: '{}' mixed with keys that use '{}' (use one kind per path)",
                               field,
                               path.orientation == PathOrientation::Target ? "target" : "rotation");
            path.orientation = kind;
            orientation_set = true;
            have_orientation = true;
            if (kind == PathOrientation::Target) {
                auto p = r.vec3("key target");
                if (!p) return p.error();
                k.target = *p;
            } else {
                glm::vec4 q;
                for (int i = 0; i < 4; ++i) {
                    auto c = r.number("key rotation");
                    if (!c) return c.error();
                    q[i] = float(*c);
                }
                float len = glm::length(q);
                if (!(std::abs(len - 1.0f) <= 1.0e-3f))
                    return r.error("key rotation: quaternion ({} {} {} {}) is not unit length "
                                   "(length {})",
                                   q.x, q.y, q.z, q.w, len);
                k.rotation = glm::normalize(glm::quat(q.w, q.x, q.y, q.z));
            }
        } else if (field == "fov") {
            if (k.yfov) return r.error("key: 'fov' given twice");
            auto f = r.number("key fov");
            if (!f) return f.error();
            if (!(*f > 0.0 && *f < 180.0))
                return r.error("key fov: {} degrees is outside (0, 180)", *f);
            k.yfov = float(*f) * kPi / 180.0f;
        } else {
            return r.error("key: unknown field '{}' (expected position, target, rotation, fov)",
                           field);
        }
    }
    if (!have_position) return r.error("key: missing 'position X Y Z'");
    if (!have_orientation) return r.error("key: missing 'target X Y Z' or 'rotation X Y Z W'");
    if (path.orientation == PathOrientation::Target && glm::length(k.target - k.position) < 1e-6f)
        return r.error("key: target equals position (the view direction is undefined)");
    path.keys.push_back(k);
    return {};
}

Status parse_light(LineReader& r, CameraPath& path, const CameraPathLimits& limits) {
    auto index = r.integer("light index", 0, limits.max_lights - 1);
    if (!index) return index.error();
    auto t = r.time("light time");
    if (!t) return t.error();
    auto it = std::find_if(path.lights.begin(), path.lights.end(),
                           [&](const LightTrack& l) { return l.light == *index; });
    if (it == path.lights.end()) {
        path.lights.push_back({*index, {}, {}});
        it = path.lights.end() - 1;
    }
    bool any = false;
    while (!r.done()) {
        std::string_view field = r.next();
        if (field == "position") {
            if (it->position.size() >= limits.max_keys)
                return r.error("light {}: more than {} position keys", *index, limits.max_keys);
            if (auto s = check_increasing(it->position, *t, r, "light position"); !s) return s;
            auto p = r.vec3("light position");
            if (!p) return p.error();
            it->position.push_back({*t, *p});
        } else if (field == "radius") {
            if (it->radius.size() >= limits.max_keys)
                return r.error("light {}: more than {} radius keys", *index, limits.max_keys);
            if (auto s = check_increasing(it->radius, *t, r, "light radius"); !s) return s;
            auto v = r.coordinate("light radius");
            if (!v) return v.error();
            if (*v < 0.0f) return r.error("light radius: {} is negative", *v);
            it->radius.push_back({*t, *v});
        } else {
            return r.error("light: unknown field '{}' (expected position, radius)", field);
        }
        any = true;
    }
    if (!any) return r.error("light: give 'position X Y Z' and/or 'radius R'");
    return {};
}

} // namespace

glm::mat4 CameraPose::world() const {
    glm::mat4 m = glm::mat4_cast(rotation);
    m[3] = glm::vec4(position, 1.0f);
    return m;
}

Result<CameraPath> parse_camera_path(std::string_view text, std::string_view file_name,
                                     const CameraPathLimits& limits) {
    if (text.size() > limits.max_bytes)
        return Error::make(Errc::InvalidData, "{}: {} bytes is larger than the {} allowed",
                           file_name, text.size(), limits.max_bytes);
    CameraPath path;
    path.source = std::string(file_name);
    bool header = false, orientation_set = false, interpolation_set = false, space_set = false;
    std::optional<double> duration;
    size_t line_no = 0, start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_no;
        if (size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        if (line.find('\0') != std::string_view::npos)
            return Error::make(Errc::ParseError, "{}:{}: NUL byte in the text", file_name, line_no);
        LineReader r(file_name, line_no, line, limits);
        if (r.done()) continue;
        std::string_view directive = r.next();
        if (!header) {
            if (directive != "penumbra-path")
                return r.error("expected the header 'penumbra-path 1' first, found '{}'",
                               directive);
            auto v = r.integer("penumbra-path version", 1, 1);
            if (!v) return v.error();
            if (auto s = r.expect_end("penumbra-path"); !s) return s.error();
            header = true;
            continue;
        }
        Status s;
        if (directive == "interpolation") {
            if (interpolation_set) return r.error("interpolation: given twice");
            std::string_view mode = r.next();
            if (mode == "catmull-rom")
                path.interpolation = PathInterpolation::CatmullRom;
            else if (mode == "linear")
                path.interpolation = PathInterpolation::Linear;
            else
                return r.error("interpolation: '{}' is not catmull-rom or linear", mode);
            interpolation_set = true;
            s = r.expect_end("interpolation");
        } else if (directive == "space") {
            if (space_set) return r.error("space: given twice");
            std::string_view mode = r.next();
            if (mode == "world")
                path.space = PathSpace::World;
            else if (mode == "bounds")
                path.space = PathSpace::Bounds;
            else
                return r.error("space: '{}' is not world or bounds", mode);
            space_set = true;
            s = r.expect_end("space");
        } else if (directive == "duration") {
            if (duration) return r.error("duration: given twice");
            auto d = r.time("duration");
            if (!d) return d.error();
            if (*d <= 0.0) return r.error("duration: must be positive");
            duration = *d;
            s = r.expect_end("duration");
        } else if (directive == "key") {
            s = parse_key(r, path, orientation_set, limits);
        } else if (directive == "light") {
            s = parse_light(r, path, limits);
        } else if (directive == "animation") {
            if (path.animation_speed.size() >= limits.max_keys)
                return r.error("animation: more than {} keys", limits.max_keys);
            auto t = r.time("animation time");
            if (!t) return t.error();
            if (auto c = check_increasing(path.animation_speed, *t, r, "animation"); !c)
                return c.error();
            auto v = r.coordinate("animation speed");
            if (!v) return v.error();
            if (*v < 0.0f) return r.error("animation speed: {} is negative", *v);
            path.animation_speed.push_back({*t, *v});
            s = r.expect_end("animation");
        } else if (directive == "mark") {
            if (path.marks.size() >= limits.max_keys)
                return r.error("mark: more than {} marks", limits.max_keys);
            auto t = r.time("mark time");
            if (!t) return t.error();
            path.marks.push_back({*t, r.rest()});
        } else {
            return r.error("unknown directive '{}' (expected interpolation, space, duration, "
                           "key, light, animation, mark)",
                           directive);
        }
        if (!s) return s.error();
    }
    if (!header)
        return Error::make(Errc::ParseError, "{}: empty: expected the header 'penumbra-path 1'",
                           file_name);
    if (path.keys.empty())
        return Error::make(Errc::InvalidData, "{}: no 'key' lines (a path needs at least one)",
                           file_name);
    path.duration = duration.value_or(path.keys.back().time);
    if (path.duration <= 0.0) path.duration = 0.0;
    for (const auto& m : path.marks)
        if (m.time > std::max(path.duration, path.keys.back().time))
            return Error::make(Errc::InvalidData,
                               "{}: mark '{}' at {} s is after the path's end "
                               "({} s)",
                               file_name, m.label, m.time, path.duration);
    return path;
}

Result<CameraPath> load_camera_path(const std::filesystem::path& file,
                                    const CameraPathLimits& limits) {
    auto text = file::read_text(file);
    if (!text) return text.error();
    return parse_camera_path(*text, file.string(), limits);
}

namespace {

// The segment [i, i+1] holding t and the local parameter u in [0,1]; i+1 == i at the ends.
struct Segment {
    size_t i = 0, j = 0;
    double u = 0.0;
};

template <class Key>
Segment find_segment(const std::vector<Key>& keys, double t) {
    if (keys.size() == 1 || !(t > keys.front().time)) return {0, 0, 0.0};
    if (t >= keys.back().time) return {keys.size() - 1, keys.size() - 1, 0.0};
    auto it = std::upper_bound(keys.begin(), keys.end(), t,
                               [](double v, const Key& k) { return v < k.time; });
    size_t j = size_t(it - keys.begin()), i = j - 1;
    double span = keys[j].time - keys[i].time;
    return {i, j, span > 0.0 ? (t - keys[i].time) / span : 0.0};
}

// d value / d time at key i (finite differences; one-sided at the ends).
template <class Key, class Get>
auto tangent(const std::vector<Key>& keys, size_t i, Get get) {
    size_t a = i > 0 ? i - 1 : i, b = i + 1 < keys.size() ? i + 1 : i;
    double dt = keys[b].time - keys[a].time;
    return (get(keys[b]) - get(keys[a])) * float(1.0 / dt);
}

// Interpolates get(key) over keys at time t.
template <class Key, class Get>
auto interpolate_keys(const std::vector<Key>& keys, double t, PathInterpolation mode, Get get) {
    Segment s = find_segment(keys, t);
    auto p0 = get(keys[s.i]);
    auto p1 = get(keys[s.j]);
    if (s.i == s.j) return p0;
    float u = float(s.u);
    if (mode == PathInterpolation::Linear) return p0 + (p1 - p0) * u;
    float h = float(keys[s.j].time - keys[s.i].time);
    auto m0 = tangent(keys, s.i, get) * h, m1 = tangent(keys, s.j, get) * h;
    float u2 = u * u, u3 = u2 * u;
    return p0 * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) + p1 * (-2 * u3 + 3 * u2) +
           m1 * (u3 - u2);
}

template <class Key>
auto interpolate_keys(const std::vector<Key>& keys, double t, PathInterpolation mode) {
    return interpolate_keys(keys, t, mode, [](const Key& k) { return k.value; });
}

glm::quat look_rotation(glm::vec3 eye, glm::vec3 target) {
    glm::vec3 f = target - eye;
    float len = glm::length(f);
    if (!(len > 1e-9f)) return glm::quat(1, 0, 0, 0);
    f /= len;
    glm::vec3 up(0, 1, 0);
    if (std::abs(glm::dot(f, up)) > 0.999f) up = glm::vec3(0, 0, -1);
    glm::vec3 x = glm::normalize(glm::cross(f, up));
    glm::vec3 y = glm::cross(x, f);
    glm::mat3 m(x, y, -f); // camera looks down its local -Z
    return glm::normalize(glm::quat_cast(m));
}

} // namespace

glm::vec3 interpolate(const std::vector<Vec3Key>& keys, double t, PathInterpolation mode) {
    return interpolate_keys(keys, t, mode);
}

float interpolate(const std::vector<ScalarKey>& keys, double t, PathInterpolation mode) {
    return interpolate_keys(keys, t, mode);
}

CameraPose CameraPath::sample(double t) const {
    CameraPose pose;
    if (keys.empty()) return pose;
    pose.position =
        interpolate_keys(keys, t, interpolation, [](const CameraKey& k) { return k.position; });
    Segment s = find_segment(keys, t);
    if (orientation == PathOrientation::Target) {
        glm::vec3 target =
            interpolate_keys(keys, t, interpolation, [](const CameraKey& k) { return k.target; });
        pose.rotation = look_rotation(pose.position, target);
    } else {
        pose.rotation = glm::slerp(keys[s.i].rotation, keys[s.j].rotation, float(s.u));
    }
    // Field of view: linear between keys that give one; a key without one takes its neighbour's.
    const auto& a = keys[s.i].yfov;
    const auto& b = keys[s.j].yfov;
    if (a && b)
        pose.yfov = *a + (*b - *a) * float(s.u);
    else
        pose.yfov = a ? a : b;
    return pose;
}

std::optional<glm::vec3> CameraPath::light_position(int light, double t) const {
    for (const auto& l : lights)
        if (l.light == light && !l.position.empty())
            return interpolate(l.position, t, interpolation);
    return std::nullopt;
}

std::optional<float> CameraPath::light_radius(int light, double t) const {
    for (const auto& l : lights)
        if (l.light == light && !l.radius.empty())
            return std::max(0.0f, interpolate(l.radius, t, PathInterpolation::Linear));
    return std::nullopt;
}

CameraPath CameraPath::to_world(glm::vec3 center, float radius) const {
    CameraPath w = *this;
    if (space == PathSpace::World) return w;
    w.space = PathSpace::World;
    for (auto& k : w.keys) {
        k.position = center + radius * k.position;
        k.target = center + radius * k.target;
    }
    for (auto& l : w.lights) {
        for (auto& k : l.position)
            k.value = center + radius * k.value;
        for (auto& k : l.radius)
            k.value *= radius;
    }
    return w;
}

float CameraPath::animation_rate(double t) const {
    if (animation_speed.empty()) return 1.0f;
    return std::max(0.0f, interpolate(animation_speed, t, PathInterpolation::Linear));
}

} // namespace penumbra::scene
