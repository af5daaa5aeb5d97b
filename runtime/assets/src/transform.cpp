// Node transforms: TRS composition and the parents-first world-matrix pass over the hierarchy.
#include "penumbra/assets/gltf.hpp"
#include "penumbra/assets/model.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra::assets {

glm::mat4 Transform::matrix() const {
    glm::mat4 t = glm::translate(glm::mat4(1.0f), translation);
    glm::mat4 r = glm::mat4_cast(rotation);
    glm::mat4 s = glm::scale(glm::mat4(1.0f), scale);
    return t * r * s;
}

std::vector<int> parents_first_order(const Model& model) {
    const int n = int(model.nodes.size());
    std::vector<int> order;
    order.reserve(model.nodes.size());
    std::vector<char> seen(model.nodes.size(), 0);
    // Iterative DFS: the importer guarantees a forest, but a hand-built Model might not be one,
    // so `seen` also stops cycles and out-of-range children here.
    std::vector<int> stack;
    auto walk = [&](int root) {
        if (root < 0 || root >= n || seen[size_t(root)]) return;
        stack.push_back(root);
        seen[size_t(root)] = 1;
        while (!stack.empty()) {
            int i = stack.back();
            stack.pop_back();
            order.push_back(i);
            const auto& kids = model.nodes[size_t(i)].children;
            for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
                if (*it < 0 || *it >= n || seen[size_t(*it)]) continue;
                seen[size_t(*it)] = 1;
                stack.push_back(*it);
            }
        }
    };
    for (int r : model.roots)
        walk(r);
    for (int i = 0; i < n; ++i)
        if (model.nodes[size_t(i)].parent < 0) walk(i);
    for (int i = 0; i < n; ++i)
        walk(i); // leftovers of a malformed hand-built Model
    return order;
}

std::vector<glm::mat4> world_matrices(const Model& model) {
    std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
    std::vector<char> done(model.nodes.size(), 0);
    for (int i : parents_first_order(model)) {
        const Node& node = model.nodes[size_t(i)];
        glm::mat4 local = node.local.matrix();
        int p = node.parent;
        bool has_parent = p >= 0 && size_t(p) < model.nodes.size() && done[size_t(p)];
        world[size_t(i)] = has_parent ? world[size_t(p)] * local : local;
        done[size_t(i)] = 1;
    }
    return world;
}

} // namespace penumbra::assets
