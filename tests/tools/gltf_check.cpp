#include "gltf_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>

namespace penumbra::test {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int components_of(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT4") return 16;
    return 0;
}

int size_of(int component_type) {
    switch (component_type) {
    case 5121:
        return 1;
    case 5123:
        return 2;
    case 5125:
        return 4;
    case 5126:
        return 4;
    default:
        return 0;
    }
}

struct Reader {
    const json& doc;
    const std::vector<uint8_t>& bin;
    std::vector<std::string>& problems;

    void fail(std::string s) { problems.push_back(std::move(s)); }

    // Raw bytes of accessor i after validating it; empty on failure.
    const uint8_t* accessor(int i, int want_type, int want_comps, size_t& count) {
        count = 0;
        if (!doc.contains("accessors") || i < 0 || i >= int(doc["accessors"].size())) {
            fail(fmt::format("accessor {} does not exist", i));
            return nullptr;
        }
        const json& a = doc["accessors"][size_t(i)];
        int ct = a.value("componentType", 0);
        int comps = components_of(a.value("type", ""));
        count = a.value("count", size_t(0));
        if (ct != want_type || comps != want_comps) {
            fail(fmt::format("accessor {}: componentType {} type {} (want {} with {} components)",
                             i, ct, a.value("type", ""), want_type, want_comps));
            return nullptr;
        }
        if (count == 0) fail(fmt::format("accessor {}: count 0", i));
        int v = a.value("bufferView", -1);
        if (v < 0 || !doc.contains("bufferViews") || v >= int(doc["bufferViews"].size())) {
            fail(fmt::format("accessor {}: bufferView {} does not exist", i, v));
            return nullptr;
        }
        const json& view = doc["bufferViews"][size_t(v)];
        size_t voff = view.value("byteOffset", size_t(0)),
               vlen = view.value("byteLength", size_t(0));
        size_t aoff = a.value("byteOffset", size_t(0));
        size_t bytes = count * size_t(comps) * size_t(size_of(ct));
        if (view.value("buffer", -1) != 0) fail(fmt::format("bufferView {}: not buffer 0", v));
        if (voff + vlen > bin.size())
            fail(fmt::format("bufferView {}: [{}, {}) beyond the {}-byte buffer", v, voff,
                             voff + vlen, bin.size()));
        if (aoff + bytes > vlen)
            fail(fmt::format("accessor {}: {} bytes at {} beyond its {}-byte view", i, bytes, aoff,
                             vlen));
        if ((voff + aoff) % size_t(size_of(ct)) != 0)
            fail(fmt::format("accessor {}: misaligned", i));
        if (view.contains("byteStride")) fail(fmt::format("bufferView {}: unexpected stride", v));
        if (voff + aoff + bytes > bin.size()) return nullptr;
        if (a.contains("min") != a.contains("max"))
            fail(fmt::format("accessor {}: min without max or max without min", i));
        if (a.contains("min") &&
            (a["min"].size() != size_t(comps) || a["max"].size() != size_t(comps)))
            fail(fmt::format("accessor {}: min/max have the wrong length", i));
        return bin.data() + voff + aoff;
    }

    template <class T, int N, int CT>
    std::vector<T> read(int i) {
        size_t count = 0;
        const uint8_t* p = accessor(i, CT, N, count);
        std::vector<T> out;
        if (!p) return out;
        out.resize(count);
        std::memcpy(out.data(), p, count * sizeof(T));
        return out;
    }

    void check_min_max(int i, const float* data, size_t count, int n) {
        const json& a = doc["accessors"][size_t(i)];
        if (!a.contains("min")) return;
        for (int c = 0; c < n; ++c) {
            float lo = INFINITY, hi = -INFINITY;
            for (size_t k = 0; k < count; ++k) {
                lo = std::min(lo, data[k * size_t(n) + size_t(c)]);
                hi = std::max(hi, data[k * size_t(n) + size_t(c)]);
            }
            if (a["min"][size_t(c)].get<float>() != lo || a["max"][size_t(c)].get<float>() != hi)
                fail(fmt::format("accessor {}: min/max component {} is [{}, {}], data [{}, {}]", i,
                                 c, a["min"][size_t(c)].get<float>(),
                                 a["max"][size_t(c)].get<float>(), lo, hi));
        }
    }
};

} // namespace

CheckedGltf check_gltf(const fs::path& path, const CheckOptions& opt) {
    CheckedGltf out;
    auto& problems = out.problems;
    std::ifstream in(path);
    if (!in) {
        problems.push_back(path.string() + ": cannot open");
        return out;
    }
    try {
        out.doc = json::parse(in);
    } catch (const std::exception& e) {
        problems.push_back(path.string() + ": JSON: " + e.what());
        return out;
    }
    const json& doc = out.doc;
    auto need = [&](bool ok, const std::string& what) {
        if (!ok) problems.push_back(what);
        return ok;
    };
    if (!need(doc.contains("asset") && doc["asset"].value("version", "") == "2.0",
              "asset.version is not \"2.0\""))
        return out;

    // Buffer: one external .bin whose byteLength is the file's size.
    if (need(doc.contains("buffers") && doc["buffers"].size() == 1, "want exactly one buffer")) {
        const json& b = doc["buffers"][0];
        fs::path bin_path = path.parent_path() / b.value("uri", "");
        std::ifstream bin(bin_path, std::ios::binary);
        if (need(bool(bin), "buffer uri " + b.value("uri", "") + " cannot be opened"))
            out.bin.assign(std::istreambuf_iterator<char>(bin), {});
        need(b.value("byteLength", size_t(0)) == out.bin.size(),
             fmt::format("buffer byteLength {} != file size {}", b.value("byteLength", 0),
                         out.bin.size()));
    }
    Reader r{doc, out.bin, problems};
    auto count_of = [&](const char* key) { return doc.contains(key) ? int(doc[key].size()) : 0; };
    const int n_nodes = count_of("nodes"), n_meshes = count_of("meshes"),
              n_skins = count_of("skins"), n_cameras = count_of("cameras"),
              n_materials = count_of("materials");
    auto in_range = [](const json& j, const char* key, int n) {
        return !j.contains(key) ||
               (j[key].is_number_integer() && j[key].get<int>() >= 0 && j[key].get<int>() < n);
    };

    // Meshes: decode, check attribute sizes, index ranges, POSITION min/max, unit normals.
    for (int m = 0; m < n_meshes; ++m) {
        std::vector<CheckedPrimitive> prims;
        for (const json& p : doc["meshes"][size_t(m)]["primitives"]) {
            CheckedPrimitive cp;
            const json& at = p["attributes"];
            if (!need(at.contains("POSITION") && at.contains("NORMAL") && p.contains("indices"),
                      fmt::format("mesh {}: POSITION, NORMAL and indices are required", m)))
                continue;
            need(p.value("mode", 4) == 4, fmt::format("mesh {}: not triangles", m));
            need(in_range(p, "material", n_materials), fmt::format("mesh {}: bad material", m));
            int pa = at["POSITION"].get<int>();
            cp.mesh.positions = r.read<glm::vec3, 3, 5126>(pa);
            if (!doc["accessors"][size_t(pa)].contains("min"))
                problems.push_back(fmt::format("mesh {}: POSITION without min/max", m));
            else
                r.check_min_max(pa, &cp.mesh.positions[0].x, cp.mesh.positions.size(), 3);
            cp.mesh.normals = r.read<glm::vec3, 3, 5126>(at["NORMAL"].get<int>());
            cp.mesh.indices = r.read<uint32_t, 1, 5125>(p["indices"].get<int>());
            const size_t nv = cp.mesh.positions.size();
            need(cp.mesh.normals.size() == nv, fmt::format("mesh {}: NORMAL count", m));
            for (const auto& n : cp.mesh.normals)
                if (std::abs(glm::length(n) - 1.0f) > 1e-3f) {
                    problems.push_back(fmt::format("mesh {}: a normal is not unit length", m));
                    break;
                }
            need(cp.mesh.indices.size() % 3 == 0, fmt::format("mesh {}: index count % 3", m));
            for (uint32_t i : cp.mesh.indices)
                if (i >= nv) {
                    problems.push_back(fmt::format("mesh {}: index {} >= {} vertices", m, i, nv));
                    break;
                }
            if (at.contains("JOINTS_0") || at.contains("WEIGHTS_0")) {
                cp.joints = r.read<glm::u16vec4, 4, 5123>(at.value("JOINTS_0", -1));
                cp.weights = r.read<glm::vec4, 4, 5126>(at.value("WEIGHTS_0", -1));
                need(cp.joints.size() == nv && cp.weights.size() == nv,
                     fmt::format("mesh {}: JOINTS_0/WEIGHTS_0 count", m));
                for (const auto& w : cp.weights)
                    if (std::abs(w.x + w.y + w.z + w.w - 1.0f) > 1e-6f ||
                        glm::any(glm::lessThan(w, glm::vec4(0.0f)))) {
                        problems.push_back(fmt::format("mesh {}: weights do not sum to 1", m));
                        break;
                    }
            }
            prims.push_back(std::move(cp));
        }
        out.meshes.push_back(std::move(prims));
    }

    // Nodes: valid references, a forest (one parent each, no cycles), roots are not children.
    std::vector<int> parent(size_t(n_nodes), -1);
    bool have_main = false;
    for (int i = 0; i < n_nodes; ++i) {
        const json& n = doc["nodes"][size_t(i)];
        need(in_range(n, "mesh", n_meshes), fmt::format("node {}: bad mesh", i));
        need(in_range(n, "skin", n_skins), fmt::format("node {}: bad skin", i));
        need(in_range(n, "camera", n_cameras), fmt::format("node {}: bad camera", i));
        need(!n.contains("skin") || n.contains("mesh"),
             fmt::format("node {}: skin without mesh", i));
        if (n.contains("rotation")) {
            glm::vec4 q(n["rotation"][0], n["rotation"][1], n["rotation"][2], n["rotation"][3]);
            need(std::abs(glm::length(q) - 1.0f) < 1e-5f,
                 fmt::format("node {}: rotation not unit", i));
        }
        if (n.value("name", "") == "main" && n.contains("camera")) have_main = true;
        for (const json& c : n.value("children", json::array())) {
            int ci = c.get<int>();
            if (!need(ci >= 0 && ci < n_nodes && ci != i, fmt::format("node {}: bad child", i)))
                continue;
            need(parent[size_t(ci)] < 0, fmt::format("node {} has two parents", ci));
            parent[size_t(ci)] = i;
        }
    }
    for (int i = 0; i < n_nodes; ++i) { // walking up must end within n_nodes steps
        int steps = 0;
        for (int p = parent[size_t(i)]; p >= 0 && steps <= n_nodes; p = parent[size_t(p)])
            ++steps;
        if (steps > n_nodes) {
            problems.push_back(fmt::format("node {} is in a cycle", i));
            break;
        }
    }
    if (need(doc.contains("scenes") && doc.value("scene", -1) == 0, "no default scene"))
        for (const json& root : doc["scenes"][0]["nodes"]) {
            int ri = root.get<int>();
            need(ri >= 0 && ri < n_nodes && parent[size_t(ri)] < 0,
                 fmt::format("scene root {} is invalid or has a parent", ri));
        }

    // Skins: one inverse bind matrix per joint, joints exist, JOINTS_0 within range.
    for (int s = 0; s < n_skins; ++s) {
        const json& sk = doc["skins"][size_t(s)];
        auto ibm = r.read<glm::mat4, 16, 5126>(sk.value("inverseBindMatrices", -1));
        need(ibm.size() == sk["joints"].size(), fmt::format("skin {}: IBM count", s));
        for (const json& j : sk["joints"])
            need(j.get<int>() >= 0 && j.get<int>() < n_nodes, fmt::format("skin {}: joint", s));
    }
    for (int i = 0; i < n_nodes; ++i) {
        const json& n = doc["nodes"][size_t(i)];
        if (!n.contains("skin") || !n.contains("mesh")) continue;
        size_t joints = doc["skins"][n["skin"].get<size_t>()]["joints"].size();
        for (const auto& prim : out.meshes[n["mesh"].get<size_t>()])
            for (const auto& j : prim.joints)
                if (glm::any(glm::greaterThanEqual(glm::uvec4(j), glm::uvec4(joints)))) {
                    problems.push_back(fmt::format("node {}: JOINTS_0 beyond the skin", i));
                    break;
                }
    }

    // Animations: increasing inputs with min/max, output count = input count, unit quaternions,
    // each (node, path) once.
    for (const json& a : doc.value("animations", json::array())) {
        std::set<std::pair<int, std::string>> targets;
        const json& samplers = a["samplers"];
        for (const json& c : a["channels"]) {
            int node = c["target"].value("node", -1);
            std::string pth = c["target"].value("path", "");
            need(node >= 0 && node < n_nodes, "animation channel: bad node");
            need(targets.insert({node, pth}).second,
                 fmt::format("animation {}: node {} {} targeted twice", a.value("name", ""), node,
                             pth));
            const json& sm = samplers[c["sampler"].get<size_t>()];
            need(sm.value("interpolation", "LINEAR") == "LINEAR", "sampler is not LINEAR");
            int in_acc = sm["input"].get<int>();
            auto times = r.read<float, 1, 5126>(in_acc);
            if (!doc["accessors"][size_t(in_acc)].contains("min"))
                problems.push_back("animation input without min/max");
            else if (!times.empty())
                r.check_min_max(in_acc, times.data(), times.size(), 1);
            for (size_t k = 1; k < times.size(); ++k)
                if (!(times[k] > times[k - 1])) {
                    problems.push_back("animation times do not increase");
                    break;
                }
            size_t count = 0;
            if (pth == "rotation") {
                auto q = r.read<glm::vec4, 4, 5126>(sm["output"].get<int>());
                count = q.size();
                for (const auto& v : q)
                    if (std::abs(glm::length(v) - 1.0f) > 1e-5f) {
                        problems.push_back("animation rotation not unit length");
                        break;
                    }
            } else {
                count = r.read<glm::vec3, 3, 5126>(sm["output"].get<int>()).size();
            }
            need(count == times.size(), "animation output count != input count");
        }
    }

    // Conventions (DESIGN.md): camera "main", point lights with extras.radius in [0.1, 1].
    int n_lights = 0;
    if (doc.contains("extensions") && doc["extensions"].contains("KHR_lights_punctual")) {
        const json& used = doc.value("extensionsUsed", json::array());
        need(std::find(used.begin(), used.end(), "KHR_lights_punctual") != used.end(),
             "KHR_lights_punctual not in extensionsUsed");
        for (const json& l : doc["extensions"]["KHR_lights_punctual"]["lights"]) {
            ++n_lights;
            need(l.value("type", "") == "point", "light is not a point light");
            float radius = l.contains("extras") ? l["extras"].value("radius", -1.0f) : -1.0f;
            need(radius >= 0.1f && radius <= 1.0f,
                 fmt::format("light {}: extras.radius {} not in [0.1, 1]", l.value("name", ""),
                             radius));
        }
    }
    for (int i = 0; i < n_nodes; ++i) {
        const json& n = doc["nodes"][size_t(i)];
        if (n.contains("extensions") && n["extensions"].contains("KHR_lights_punctual")) {
            int li = n["extensions"]["KHR_lights_punctual"].value("light", -1);
            need(li >= 0 && li < n_lights, fmt::format("node {}: bad light", i));
        }
    }
    if (opt.require_camera_and_light) {
        need(have_main, "no camera node named \"main\"");
        need(n_lights > 0, "no lights");
    }
    return out;
}

} // namespace penumbra::test
