// Import step 3: cameras, KHR_lights_punctual lights, nodes (TRS or matrix), the hierarchy
// (two parents and cycles are errors), the default scene's roots, skins, and the checks that tie
// skins to the meshes they deform.
#include "accessor.hpp"
#include "import_context.hpp"

#include "penumbra/assets/geometry.hpp"
#include "penumbra/core/limits.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::assets::detail {
namespace {

bool finite_all(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

// extras.radius when the object has one (DESIGN: the light sphere's radius in scene units).
std::optional<double> extras_radius(const tinygltf::Value& extras) {
    if (!extras.IsObject() || !extras.Has("radius")) return std::nullopt;
    const tinygltf::Value& r = extras.Get("radius");
    if (!r.IsNumber()) return std::nullopt;
    return r.GetNumberAsDouble();
}

float checked_radius(ImportContext& ctx, double r, const std::string& owner) {
    if (!std::isfinite(r) || r < 0.0) {
        ctx.warn("{} has extras.radius {}; a radius must be finite and >= 0, so 0 is used "
                 "(hard shadows)",
                 owner, r);
        return 0.0f;
    }
    return float(r);
}

void import_cameras(ImportContext& ctx, Model& model) {
    for (size_t i = 0; i < ctx.gm.cameras.size(); ++i) {
        const tinygltf::Camera& gc = ctx.gm.cameras[i];
        Camera c;
        c.name = gc.name;
        if (gc.type == "orthographic") {
            const auto& o = gc.orthographic;
            c.perspective = false;
            c.xmag = float(o.xmag);
            c.ymag = float(o.ymag);
            c.znear = float(o.znear);
            c.zfar = float(o.zfar);
            if (!std::isfinite(c.xmag) || !std::isfinite(c.ymag) || c.xmag == 0.0f ||
                c.ymag == 0.0f) {
                ctx.warn("camera {} has invalid xmag/ymag; 1 is used", i);
                c.xmag = c.ymag = 1.0f;
            }
            if (!std::isfinite(c.znear) || !std::isfinite(c.zfar) || c.znear < 0.0f ||
                c.zfar <= c.znear) {
                ctx.warn("camera {} has invalid znear/zfar; 0.05 / 1000 are used", i);
                c.znear = 0.05f;
                c.zfar = 1000.0f;
            }
        } else {
            if (gc.type != "perspective")
                ctx.warn("camera {} has type '{}'; read as perspective", i, gc.type);
            const auto& p = gc.perspective;
            // aspectRatio is ignored: the image being rendered gives it (DESIGN conventions).
            if (std::isfinite(p.yfov) && p.yfov > 0.0 && p.yfov < 3.14159)
                c.yfov = float(p.yfov);
            else
                ctx.warn("camera {} has yfov {}; {} is used", i, p.yfov, c.yfov);
            if (std::isfinite(p.znear) && p.znear > 0.0)
                c.znear = float(p.znear);
            else
                ctx.warn("camera {} has znear {}; {} is used", i, p.znear, c.znear);
            if (std::isfinite(p.zfar) && (p.zfar == 0.0 || p.zfar > c.znear))
                c.zfar = float(p.zfar);
            else
                ctx.warn("camera {} has zfar {}; an infinite far plane is used", i, p.zfar);
        }
        model.cameras.push_back(c);
    }
}

void import_lights(ImportContext& ctx, Model& model, std::vector<char>& radius_from_light) {
    for (size_t i = 0; i < ctx.gm.lights.size(); ++i) {
        const tinygltf::Light& gl = ctx.gm.lights[i];
        Light l;
        l.name = gl.name;
        std::string label =
            gl.name.empty() ? fmt::format("light {}", i) : fmt::format("light {} '{}'", i, gl.name);
        if (gl.type != "point")
            ctx.warn("{} is a {} light; imported as a point light (spherical lights only)", label,
                     gl.type.empty() ? std::string("typeless") : gl.type);
        if (gl.color.size() == 3 && finite_all(gl.color))
            l.color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
        else if (!gl.color.empty())
            ctx.warn("{} has an invalid color; white is used", label);
        if (std::isfinite(gl.intensity) && gl.intensity >= 0.0)
            l.intensity = float(gl.intensity);
        else
            ctx.warn("{} has intensity {}; 1 is used", label, gl.intensity);
        if (std::isfinite(gl.range) && gl.range >= 0.0)
            l.range = float(gl.range);
        else
            ctx.warn("{} has range {}; infinite is used", label, gl.range);
        auto r = extras_radius(gl.extras);
        radius_from_light.push_back(r.has_value());
        if (r) l.radius = checked_radius(ctx, *r, label);
        model.lights.push_back(l);
    }
}

Status node_transform(ImportContext& ctx, const tinygltf::Node& gn, int i, Transform& out) {
    const std::string label = ctx.node_label(i);
    if (!gn.matrix.empty()) {
        if (gn.matrix.size() != 16 || !finite_all(gn.matrix))
            return ctx.error(Errc::InvalidData, "{} has an invalid matrix ({} values{})", label,
                             gn.matrix.size(), finite_all(gn.matrix) ? "" : ", not all finite");
        glm::mat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m[c][r] = float(gn.matrix[size_t(c * 4 + r)]);
        if (auto t = decompose_trs(m)) {
            out = *t;
        } else {
            ctx.warn("{} has a matrix with shear or projection, which TRS cannot express; the "
                     "nearest TRS is used",
                     label);
            out = *decompose_trs(m, INFINITY);
        }
        return {};
    }
    auto bad = [&](const char* what) {
        return ctx.error(Errc::InvalidData, "{} has an invalid {}", label, what);
    };
    if (!gn.translation.empty()) {
        if (gn.translation.size() != 3 || !finite_all(gn.translation)) return bad("translation");
        out.translation = glm::vec3(gn.translation[0], gn.translation[1], gn.translation[2]);
    }
    if (!gn.rotation.empty()) {
        if (gn.rotation.size() != 4 || !finite_all(gn.rotation)) return bad("rotation");
        // glTF stores x, y, z, w; glm::quat's constructor takes w first.
        glm::quat q(float(gn.rotation[3]), float(gn.rotation[0]), float(gn.rotation[1]),
                    float(gn.rotation[2]));
        float len = glm::length(q);
        if (!(len > 0.0f)) {
            ctx.warn("{} has a zero rotation quaternion; identity is used", label);
            q = glm::quat(1, 0, 0, 0);
        } else {
            if (std::abs(len - 1.0f) > 1e-3f)
                ctx.warn("{} has a rotation of length {}; normalised", label, len);
            q /= len;
        }
        out.rotation = q;
    }
    if (!gn.scale.empty()) {
        if (gn.scale.size() != 3 || !finite_all(gn.scale)) return bad("scale");
        out.scale = glm::vec3(gn.scale[0], gn.scale[1], gn.scale[2]);
    }
    return {};
}

Status import_nodes(ImportContext& ctx, Model& model) {
    const auto& gm = ctx.gm;
    const size_t count = gm.nodes.size();
    auto check_ref = [&](int i, int ref, size_t size, const char* what) -> Status {
        if (ref < -1 || (ref >= 0 && size_t(ref) >= size))
            return ctx.error(Errc::InvalidData,
                             "{} refers to {} {}, which does not exist (the "
                             "file has {})",
                             ctx.node_label(i), what, ref, size);
        return {};
    };
    for (size_t i = 0; i < count; ++i) {
        const tinygltf::Node& gn = gm.nodes[i];
        const int ii = int(i);
        Node n;
        n.name = gn.name;
        if (auto s = node_transform(ctx, gn, ii, n.local); !s) return s;
        if (auto s = check_ref(ii, gn.mesh, model.meshes.size(), "mesh"); !s) return s;
        if (auto s = check_ref(ii, gn.skin, gm.skins.size(), "skin"); !s) return s;
        if (auto s = check_ref(ii, gn.camera, model.cameras.size(), "camera"); !s) return s;
        n.mesh = gn.mesh;
        n.skin = gn.skin;
        n.camera = gn.camera;
        if (auto it = gn.extensions.find("KHR_lights_punctual"); it != gn.extensions.end()) {
            const tinygltf::Value& ext = it->second;
            if (ext.IsObject() && ext.Has("light") && ext.Get("light").IsNumber()) {
                int light = ext.Get("light").GetNumberAsInt();
                if (auto s = check_ref(ii, light, model.lights.size(), "light"); !s) return s;
                n.light = light;
            } else {
                ctx.warn("{} has a KHR_lights_punctual extension without a light index; ignored",
                         ctx.node_label(ii));
            }
        }
        n.children = gn.children;
        // tinygltf re-serialises the parsed value (load() turns that on), so the text is valid
        // JSON whatever the file held: a node's extras can never fail a load.
        n.extras = gn.extras_json_string;
        model.nodes.push_back(std::move(n));
    }

    // glTF 3.5.3: the hierarchy is a forest: one parent at most, no cycles.
    for (size_t p = 0; p < count; ++p)
        for (int c : model.nodes[p].children) {
            if (c < 0 || size_t(c) >= count)
                return ctx.error(Errc::InvalidData,
                                 "{} has child {}, which does not exist (the "
                                 "file has {} nodes)",
                                 ctx.node_label(int(p)), c, count);
            int& parent = model.nodes[size_t(c)].parent;
            if (parent >= 0)
                return ctx.error(Errc::InvalidData,
                                 "{} has two parents ({} and {}); the node hierarchy must be a "
                                 "tree",
                                 ctx.node_label(c), ctx.node_label(parent), ctx.node_label(int(p)));
            parent = int(p);
        }
    // With one parent each, a node lies on (or below) a cycle exactly when walking up from it
    // never reaches a root. Walk up from each node at most `count` steps.
    std::vector<char> reaches_root(count, 0);
    for (size_t i = 0; i < count; ++i) {
        int at = int(i);
        size_t steps = 0;
        while (at >= 0 && !reaches_root[size_t(at)] && steps <= count) {
            at = model.nodes[size_t(at)].parent;
            ++steps;
        }
        if (steps > count) {
            // `at` is now on the cycle itself.
            return ctx.error(Errc::InvalidData, "the node hierarchy has a cycle through {}",
                             ctx.node_label(at));
        }
        for (int up = int(i); up >= 0 && !reaches_root[size_t(up)];
             up = model.nodes[size_t(up)].parent)
            reaches_root[size_t(up)] = 1;
    }
    return {};
}

Status import_roots(ImportContext& ctx, Model& model) {
    const auto& gm = ctx.gm;
    if (gm.scenes.empty()) {
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (model.nodes[i].parent < 0) model.roots.push_back(int(i));
        return {};
    }
    int scene = gm.defaultScene;
    if (scene < 0 || size_t(scene) >= gm.scenes.size()) {
        if (scene >= 0)
            ctx.warn("the default scene {} does not exist (the file has {}); scene 0 is used",
                     scene, gm.scenes.size());
        scene = 0;
    }
    for (int r : gm.scenes[size_t(scene)].nodes) {
        if (r < 0 || size_t(r) >= model.nodes.size())
            return ctx.error(Errc::InvalidData,
                             "scene {} lists node {}, which does not exist "
                             "(the file has {})",
                             scene, r, model.nodes.size());
        if (model.nodes[size_t(r)].parent >= 0) {
            ctx.warn("scene {} lists {}, which is not a root (its parent is {}); ignored there",
                     scene, ctx.node_label(r), ctx.node_label(model.nodes[size_t(r)].parent));
            continue;
        }
        if (std::find(model.roots.begin(), model.roots.end(), r) == model.roots.end())
            model.roots.push_back(r);
    }
    return {};
}

Status import_skins(ImportContext& ctx, Model& model) {
    const auto& gm = ctx.gm;
    for (size_t si = 0; si < gm.skins.size(); ++si) {
        const tinygltf::Skin& gs = gm.skins[si];
        std::string label =
            gs.name.empty() ? fmt::format("skin {}", si) : fmt::format("skin {} '{}'", si, gs.name);
        Skin skin;
        skin.name = gs.name;
        if (gs.joints.empty()) return ctx.error(Errc::InvalidData, "{} has no joints", label);
        if (gs.joints.size() > limits::kMaxJoints)
            return ctx.error(Errc::Unsupported, "{} has {} joints; at most {} are supported", label,
                             gs.joints.size(), limits::kMaxJoints);
        for (int j : gs.joints)
            if (j < 0 || size_t(j) >= model.nodes.size())
                return ctx.error(Errc::InvalidData,
                                 "{} has joint node {}, which does not exist (the file has {} "
                                 "nodes)",
                                 label, j, model.nodes.size());
        skin.joints = gs.joints;
        const size_t jc = skin.joints.size();
        if (gs.inverseBindMatrices >= 0) {
            auto m = read_floats(ctx, gs.inverseBindMatrices,
                                 {label + " inverseBindMatrices", kMat4, kF32, jc, true});
            if (!m) return m.error();
            skin.inverse_bind.resize(jc);
            for (size_t j = 0; j < jc; ++j)
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r)
                        skin.inverse_bind[j][c][r] = (*m)[16 * j + size_t(c * 4 + r)];
        } else {
            skin.inverse_bind.assign(jc, glm::mat4(1.0f));
        }
        if (gs.skeleton >= 0 && size_t(gs.skeleton) < model.nodes.size())
            skin.skeleton = gs.skeleton;
        else if (gs.skeleton >= 0)
            ctx.warn("{} has skeleton node {}, which does not exist; ignored", label, gs.skeleton);
        model.skins.push_back(std::move(skin));
    }
    return {};
}

// A joint index at or past the skin's joint count would index past the joint palette. A viewer
// repairs it, and so do we: the influence is moved to joint 0 with weight 0 (then the vertex is
// renormalised), with one warning per primitive.
void check_skinned_meshes(ImportContext& ctx, Model& model) {
    for (size_t ni = 0; ni < model.nodes.size(); ++ni) {
        Node& node = model.nodes[ni];
        if (node.skin < 0) continue;
        const std::string label = ctx.node_label(int(ni));
        if (node.mesh < 0) {
            ctx.warn("{} has skin {} but no mesh; the skin is ignored", label, node.skin);
            node.skin = -1;
            continue;
        }
        const size_t jc = model.skins[size_t(node.skin)].joints.size();
        Mesh& mesh = model.meshes[size_t(node.mesh)];
        size_t skinned = 0;
        for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            Primitive& prim = mesh.primitives[pi];
            std::string where = fmt::format("{} primitive {}", ctx.mesh_label(node.mesh), pi);
            if (prim.influence_sets() == 0) continue;
            ++skinned;
            size_t bad = 0;
            uint32_t worst = 0;
            for (int s = 0; s < int(prim.influence_sets()); ++s)
                for (size_t v = 0; v < prim.vertex_count(); ++v)
                    for (int k = 0; k < 4; ++k)
                        if (prim.joints[s][v][k] >= jc) {
                            worst = std::max<uint32_t>(worst, prim.joints[s][v][k]);
                            prim.joints[s][v][k] = 0;
                            prim.weights[s][v][k] = 0.0f;
                            ++bad;
                        }
            if (bad) {
                ctx.warn("{} (skinned by {} with skin {} of {} joints) has {} influences on "
                         "joint indices >= {} (largest {}); they were given weight 0 on joint 0",
                         where, label, node.skin, jc, bad, jc, worst);
                normalise_skin_weights(ctx, prim, where);
            }
        }
        if (skinned == 0) {
            ctx.warn("{} has skin {} but {} has no JOINTS_0/WEIGHTS_0; drawn unskinned", label,
                     node.skin, ctx.mesh_label(node.mesh));
            node.skin = -1;
        } else if (skinned < mesh.primitives.size()) {
            ctx.warn("{} has skin {} but {} of the {} primitives of {} have no JOINTS/WEIGHTS; "
                     "those are drawn unskinned",
                     label, node.skin, mesh.primitives.size() - skinned, mesh.primitives.size(),
                     ctx.mesh_label(node.mesh));
        }
    }
}

void node_morph_weights(ImportContext& ctx, Model& model) {
    for (size_t ni = 0; ni < model.nodes.size(); ++ni) {
        Node& node = model.nodes[ni];
        const std::vector<double>& gw = ctx.gm.nodes[ni].weights;
        if (node.mesh < 0) {
            if (!gw.empty())
                ctx.warn("{} has morph weights but no mesh; ignored", ctx.node_label(int(ni)));
            continue;
        }
        const std::vector<float>& defaults = model.meshes[size_t(node.mesh)].default_weights;
        if (gw.empty()) {
            node.morph_weights = defaults;
            continue;
        }
        if (gw.size() != defaults.size())
            ctx.warn("{} has {} morph weights for {} targets; padded / cut with zeros",
                     ctx.node_label(int(ni)), gw.size(), defaults.size());
        node.morph_weights.assign(defaults.size(), 0.0f);
        for (size_t k = 0; k < std::min(gw.size(), defaults.size()); ++k)
            node.morph_weights[k] = std::isfinite(gw[k]) ? float(gw[k]) : 0.0f;
    }
}

// Lights without extras.radius take it from the node that places them (DESIGN conventions).
// Two nodes that give one light different radii get their own copies of the light.
void light_radius_from_nodes(ImportContext& ctx, Model& model,
                             const std::vector<char>& radius_from_light) {
    std::vector<char> assigned(model.lights.size(), 0);
    for (size_t ni = 0; ni < model.nodes.size(); ++ni) {
        Node& node = model.nodes[ni];
        if (node.light < 0) continue;
        auto r = extras_radius(ctx.gm.nodes[ni].extras);
        if (!r) continue;
        const size_t li = size_t(node.light);
        float radius = checked_radius(ctx, *r, ctx.node_label(int(ni)));
        if (li < radius_from_light.size() && radius_from_light[li]) {
            if (radius != model.lights[li].radius)
                ctx.warn("{} has extras.radius {} but its light has {}; the light's is used",
                         ctx.node_label(int(ni)), radius, model.lights[li].radius);
            continue;
        }
        if (!assigned[li]) {
            model.lights[li].radius = radius;
            assigned[li] = 1;
        } else if (model.lights[li].radius != radius) {
            Light copy = model.lights[li];
            copy.radius = radius;
            node.light = int(model.lights.size());
            model.lights.push_back(copy);
            assigned.push_back(1);
        }
    }
}

} // namespace

Status import_scene(ImportContext& ctx, Model& model) {
    import_cameras(ctx, model);
    std::vector<char> radius_from_light;
    import_lights(ctx, model, radius_from_light);
    if (auto s = import_nodes(ctx, model); !s) return s;
    if (auto s = import_roots(ctx, model); !s) return s;
    if (auto s = import_skins(ctx, model); !s) return s;
    check_skinned_meshes(ctx, model);
    node_morph_weights(ctx, model);
    light_radius_from_nodes(ctx, model, radius_from_light);
    return {};
}

} // namespace penumbra::assets::detail
