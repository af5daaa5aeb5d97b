#include "penumbra/shadow/debug_view.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

namespace penumbra::shadow {

void ShadowDebugView::execute(render::FrameContext& ctx) {
    if (failed_ || (!options_.wedges && !options_.silhouettes)) return;
    if (!program_.valid()) {
        auto p = ctx.shaders.load("shadow_debug_lines",
                                  {"shadow/debug_lines.vert", "shadow/debug_lines.frag"});
        if (!p) {
            log::error("shadow", "{}", p.error().message);
            failed_ = true;
            return;
        }
        program_ = *p;
    }
    const FrameShadows& f = frame_;
    // Lines: each hull triangle's three edges, then the silhouette edges.
    scratch_.clear();
    std::vector<std::pair<uint32_t, uint32_t>> light_ranges; // [first, count) per light
    for (const auto& r : f.lights) {
        uint32_t first = uint32_t(scratch_.size());
        auto add_range = [&](uint32_t begin, uint32_t count) {
            for (uint32_t i = begin; i + 2 < begin + count; i += 3)
                for (int e = 0; e < 3; ++e) {
                    scratch_.push_back(f.vertices[f.indices[i + uint32_t(e)]].position);
                    scratch_.push_back(f.vertices[f.indices[i + uint32_t((e + 1) % 3)]].position);
                }
        };
        if (options_.wedges) {
            add_range(r.far_first, r.far_count);
            add_range(r.near_first, r.near_count);
        }
        light_ranges.emplace_back(first, uint32_t(scratch_.size()) - first);
    }
    uint32_t sil_first = uint32_t(scratch_.size());
    if (options_.silhouettes)
        for (const glm::vec3& p : f.silhouette_lines)
            scratch_.push_back(glm::vec4(p, 1.0f));
    uint32_t sil_count = uint32_t(scratch_.size()) - sil_first;
    if (scratch_.empty()) return;
    bool new_store = lines_.ensure_capacity(scratch_.size() * sizeof(glm::vec4));
    lines_.update(0, std::span<const glm::vec4>(scratch_));
    if (!vao_ || new_store) {
        vao_ = gpu::VertexArray::create();
        vao_.attribute(0, 0, 4, GL_FLOAT);
        vao_.vertex_buffer(0, lines_, 0, sizeof(glm::vec4));
    }
    const gpu::Program& p = ctx.shaders.get(program_);
    p.use();
    vao_.bind();
    glEnable(GL_DEPTH_CLAMP);
    const glm::vec4 colors[4] = {{1.0f, 0.55f, 0.1f, 1.0f},
                                 {0.2f, 0.8f, 1.0f, 1.0f},
                                 {0.6f, 1.0f, 0.3f, 1.0f},
                                 {1.0f, 0.3f, 0.8f, 1.0f}};
    for (size_t k = 0; k < light_ranges.size(); ++k) {
        if (!light_ranges[k].second) continue;
        p.set("u_color", colors[k % 4]);
        glDrawArrays(GL_LINES, GLint(light_ranges[k].first), GLsizei(light_ranges[k].second));
    }
    if (sil_count) {
        glDisable(GL_DEPTH_TEST); // silhouettes on top
        p.set("u_color", glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
        glDrawArrays(GL_LINES, GLint(sil_first), GLsizei(sil_count));
        glEnable(GL_DEPTH_TEST);
    }
    glDisable(GL_DEPTH_CLAMP);
}

} // namespace penumbra::shadow
