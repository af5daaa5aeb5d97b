#include "penumbra/contentgen/humanoid_gltf.hpp"

#include "penumbra/core/check.hpp"

namespace penumbra::contentgen {
namespace gltf = meshgen::gltf;

HumanoidData write_humanoid_data(gltf::Writer& w, const Humanoid& h,
                                 const gltf::Material& material) {
    HumanoidData d;
    gltf::SkinAttributes skin{h.joint_indices, h.weights};
    d.mesh = w.add_mesh("humanoid", h.mesh, w.add_material(material), &skin);
    auto ibm = h.inverse_bind_matrices();
    d.inverse_bind = w.add_matrices(ibm);
    for (const Clip& c : h.clips) {
        HumanoidData::ClipData cd;
        cd.times = w.add_times(c.times);
        for (const RotationTrack& t : c.tracks)
            cd.rotations.push_back(w.add_rotations(t.keys));
        cd.root_translation = w.add_vec3(c.root_translation, false);
        d.clips.push_back(std::move(cd));
    }
    return d;
}

HumanoidInstance add_humanoid_instance(gltf::Writer& w, const Humanoid& h, const HumanoidData& data,
                                       const std::string& prefix, const glm::vec3& position,
                                       float yaw) {
    HumanoidInstance inst;
    gltf::Node root;
    root.name = prefix;
    root.translation = position;
    root.rotation = glm::angleAxis(yaw, glm::vec3(0, 1, 0));
    inst.root = w.add_node(root);
    for (size_t j = 0; j < h.joints.size(); ++j) {
        gltf::Node n;
        n.name = prefix + "_" + h.joints[j].name;
        n.translation = h.local_translation(int(j));
        int node = w.add_node(n);
        inst.joint_nodes.push_back(node);
        int parent = h.joints[j].parent;
        w.add_child(parent < 0 ? inst.root : inst.joint_nodes[size_t(parent)], node);
    }
    inst.skin =
        w.add_skin(prefix + "_skin", inst.joint_nodes, data.inverse_bind, inst.joint_nodes[0]);
    gltf::Node mesh_node;
    mesh_node.name = prefix + "_mesh";
    mesh_node.mesh = data.mesh;
    mesh_node.skin = inst.skin;
    inst.mesh_node = w.add_node(mesh_node);
    w.add_root(inst.root);
    w.add_root(inst.mesh_node);
    return inst;
}

void add_humanoid_animations(gltf::Writer& w, const Humanoid& h, const HumanoidData& data,
                             const std::vector<HumanoidInstance>& instances) {
    PENUMBRA_CHECK(data.clips.size() == h.clips.size(), "clip data does not match the humanoid");
    for (size_t c = 0; c < h.clips.size(); ++c) {
        const auto& cd = data.clips[c];
        std::vector<gltf::Channel> channels;
        for (const HumanoidInstance& inst : instances) {
            channels.push_back(
                {inst.joint_nodes[0], gltf::Path::Translation, cd.times, cd.root_translation});
            for (size_t t = 0; t < h.clips[c].tracks.size(); ++t) {
                int joint = h.clips[c].tracks[t].joint;
                channels.push_back({inst.joint_nodes[size_t(joint)], gltf::Path::Rotation, cd.times,
                                    cd.rotations[t]});
            }
        }
        w.add_animation(h.clips[c].name, channels);
    }
}

} // namespace penumbra::contentgen
