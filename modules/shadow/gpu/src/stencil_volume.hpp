// Shared by the hard-volume and Heckbert/Herf passes: counting a closed shadow volume into the
// stencil buffer (Everitt & Kilgard). Internal to shadow_gpu.
#pragma once

#include "penumbra/gpu/gl.hpp"

namespace penumbra::shadow::detail {

// Stencil-only count of `count` vertices from `first` of the bound VAO (homogeneous positions,
// the volume shader bound). Both faces in one draw, INCR/DECR_WRAP so the 8-bit count wraps
// instead of saturating. z-pass (counts in front of the scene: right where the eye is outside
// every volume) or z-fail (counts behind the scene: right everywhere, needs both caps; the far
// cap at infinity lies on the far plane of the infinite projection, depth clamp keeps it).
inline void count_volume_stencil(GLint first, GLsizei count, bool zfail) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER); // reversed-Z
    glDisable(GL_CULL_FACE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    if (zfail) {
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
    } else {
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    }
    glEnable(GL_DEPTH_CLAMP);
    if (count > 0) glDrawArrays(GL_TRIANGLES, first, count);
    glDisable(GL_DEPTH_CLAMP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// After counting: the next draws touch only pixels whose count is 0 (lit), no depth test.
inline void stencil_select_lit() {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

} // namespace penumbra::shadow::detail
