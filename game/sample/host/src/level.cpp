#include "penumbra/game/level.hpp"

#include "penumbra/core/file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::game {

float Heightfield::at(float x, float z) const {
    if (cells_x <= 0 || cells_z <= 0 || heights.size() != size_t((cells_x + 1) * (cells_z + 1)))
        return 0.0f;
    if (!std::isfinite(x) || !std::isfinite(z)) return 0.0f;
    float fx = std::clamp((x / size_x + 0.5f) * float(cells_x), 0.0f, float(cells_x));
    float fz = std::clamp((z / size_z + 0.5f) * float(cells_z), 0.0f, float(cells_z));
    int i = std::min(int(fx), cells_x - 1), j = std::min(int(fz), cells_z - 1);
    float u = fx - float(i), v = fz - float(j);
    auto h = [&](int a, int b) { return heights[size_t(b * (cells_x + 1) + a)]; };
    return (1 - v) * ((1 - u) * h(i, j) + u * h(i + 1, j)) +
           v * ((1 - u) * h(i, j + 1) + u * h(i + 1, j + 1));
}

namespace {

using nlohmann::json;

struct Reader {
    const std::string& name;
    Error fail(const std::string& field, const char* what) const {
        return Error::make(Errc::InvalidData, "{}: '{}' {}", name, field, what);
    }
    Result<float> number(const json& j, const std::string& field) const {
        if (!j.is_number()) return fail(field, "must be a number");
        float f = j.get<float>();
        if (!std::isfinite(f)) return fail(field, "must be finite");
        return f;
    }
    Result<GameVec3> vec3(const json& j, const std::string& field) const {
        if (!j.is_array() || j.size() != 3) return fail(field, "must be an array of 3 numbers");
        GameVec3 v{};
        float* out[3] = {&v.x, &v.y, &v.z};
        for (size_t i = 0; i < 3; ++i) {
            auto f = number(j[i], field);
            if (!f) return f.error();
            *out[i] = *f;
        }
        return v;
    }
    Result<float> member(const json& obj, const char* key, const std::string& where) const {
        std::string field = where.empty() ? key : where + "." + key;
        if (!obj.contains(key)) return fail(field, "is missing");
        return number(obj[key], field);
    }
};

#define PENUMBRA_TRY(var, expr)                                                                    \
    auto var##_r = (expr);                                                                         \
    if (!var##_r) return var##_r.error();                                                          \
    auto var = *var##_r

} // namespace

Result<LevelData> parse_level(std::string_view text, const std::string& name) {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
        return Error::make(Errc::ParseError, "{}: not a JSON object", name);
    Reader r{name};
    LevelData d;
    GameLevel& L = d.level;
    if (!j.contains("start")) return r.fail("start", "is missing");
    if (!j.contains("goal")) return r.fail("goal", "is missing");
    PENUMBRA_TRY(start, r.vec3(j["start"], "start"));
    PENUMBRA_TRY(goal, r.vec3(j["goal"], "goal"));
    PENUMBRA_TRY(yaw, r.member(j, "start_yaw", ""));
    PENUMBRA_TRY(goal_radius, r.member(j, "goal_radius", ""));
    if (goal_radius <= 0.0f) return r.fail("goal_radius", "must be positive");
    L.start = start;
    L.start_yaw = yaw;
    L.goal = goal;
    L.goal_radius = goal_radius;
    if (!j.contains("bounds") || !j["bounds"].is_array() || j["bounds"].size() != 4)
        return r.fail("bounds", "must be [min_x, min_z, max_x, max_z]");
    float b[4];
    for (size_t i = 0; i < 4; ++i) {
        PENUMBRA_TRY(f, r.number(j["bounds"][i], "bounds"));
        b[i] = f;
    }
    if (b[0] >= b[2] || b[1] >= b[3]) return r.fail("bounds", "is empty");
    L.min_x = b[0], L.min_z = b[1], L.max_x = b[2], L.max_z = b[3];

    const json& lights = j.contains("lights") ? j["lights"] : json::array();
    if (!lights.is_array()) return r.fail("lights", "must be an array");
    if (lights.size() > kGameMaxLights) return r.fail("lights", "has more than 4 entries");
    for (size_t k = 0; k < lights.size(); ++k) {
        const json& l = lights[k];
        std::string where = "lights[" + std::to_string(k) + "]";
        if (!l.is_object()) return r.fail(where, "must be an object");
        GameLight& g = L.lights[k];
        if (!l.contains("centre")) return r.fail(where + ".centre", "is missing");
        if (!l.contains("color")) return r.fail(where + ".color", "is missing");
        if (!l.contains("axes") || !l["axes"].is_array() || l["axes"].size() != 2)
            return r.fail(where + ".axes", "must be [x, z]");
        PENUMBRA_TRY(c, r.vec3(l["centre"], where + ".centre"));
        PENUMBRA_TRY(col, r.vec3(l["color"], where + ".color"));
        PENUMBRA_TRY(ax, r.number(l["axes"][0], where + ".axes"));
        PENUMBRA_TRY(az, r.number(l["axes"][1], where + ".axes"));
        PENUMBRA_TRY(bob, r.member(l, "bob", where));
        PENUMBRA_TRY(omega, r.member(l, "omega", where));
        PENUMBRA_TRY(phase, r.member(l, "phase", where));
        PENUMBRA_TRY(radius, r.member(l, "radius", where));
        PENUMBRA_TRY(intensity, r.member(l, "intensity", where));
        if (radius < 0.0f) return r.fail(where + ".radius", "must be >= 0");
        if (intensity < 0.0f) return r.fail(where + ".intensity", "must be >= 0");
        g.centre = c, g.color = col, g.axis_x = ax, g.axis_z = az, g.bob = bob;
        g.omega = omega, g.phase = phase, g.radius = radius, g.intensity = intensity;
        g.visibility = 1.0f;
        d.light_names.push_back(l.contains("name") && l["name"].is_string()
                                    ? l["name"].get<std::string>()
                                    : "light" + std::to_string(k));
    }
    L.light_count = uint32_t(std::min<size_t>(lights.size(), 3));

    const json& cols = j.contains("colliders") ? j["colliders"] : json::array();
    if (!cols.is_array()) return r.fail("colliders", "must be an array");
    if (cols.size() > kGameMaxColliders) return r.fail("colliders", "has more than 64 entries");
    for (size_t i = 0; i < cols.size(); ++i) {
        std::string where = "colliders[" + std::to_string(i) + "]";
        if (!cols[i].is_array() || cols[i].size() != 4)
            return r.fail(where, "must be [min_x, min_z, max_x, max_z]");
        float c[4];
        for (size_t k = 0; k < 4; ++k) {
            PENUMBRA_TRY(f, r.number(cols[i][k], where));
            c[k] = f;
        }
        if (c[0] > c[2] || c[1] > c[3]) return r.fail(where, "has min > max");
        L.colliders[i] = {c[0], c[1], c[2], c[3]};
    }
    L.collider_count = uint32_t(cols.size());

    if (j.contains("terrain")) {
        const json& t = j["terrain"];
        if (!t.is_object() || !t.contains("cells") || !t.contains("size") ||
            !t.contains("heights") || !t["cells"].is_array() || t["cells"].size() != 2 ||
            !t["size"].is_array() || t["size"].size() != 2 || !t["heights"].is_array())
            return r.fail("terrain", "must have cells [x, z], size [x, z] and heights");
        Heightfield& h = d.terrain;
        if (!t["cells"][0].is_number_integer() || !t["cells"][1].is_number_integer())
            return r.fail("terrain.cells", "must be integers");
        h.cells_x = t["cells"][0].get<int>();
        h.cells_z = t["cells"][1].get<int>();
        if (h.cells_x < 1 || h.cells_z < 1 || h.cells_x > 4096 || h.cells_z > 4096)
            return r.fail("terrain.cells", "must be in [1, 4096]");
        PENUMBRA_TRY(sx, r.number(t["size"][0], "terrain.size"));
        PENUMBRA_TRY(sz, r.number(t["size"][1], "terrain.size"));
        if (sx <= 0.0f || sz <= 0.0f) return r.fail("terrain.size", "must be positive");
        h.size_x = sx, h.size_z = sz;
        size_t want = size_t(h.cells_x + 1) * size_t(h.cells_z + 1);
        if (t["heights"].size() != want)
            return Error::make(Errc::InvalidData,
                               "{}: 'terrain.heights' has {} entries, {} expected", name,
                               t["heights"].size(), want);
        h.heights.reserve(want);
        for (const json& v : t["heights"]) {
            PENUMBRA_TRY(f, r.number(v, "terrain.heights"));
            h.heights.push_back(f);
        }
    }
    return d;
}

Result<LevelData> load_level(const std::filesystem::path& json_file) {
    auto text = file::read_text(json_file);
    if (!text) return text.error();
    return parse_level(*text, json_file.string());
}

} // namespace penumbra::game
