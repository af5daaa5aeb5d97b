#version 450 core
// The exact method's resolve, the stencil's part: a full-screen triangle that keeps (and so marks
// in the stencil) only the pixels whose list is not empty. The resolve then runs against that
// stencil with early tests: on llvmpipe a block every lane of which fails the stencil test never
// runs the fragment shader, while one whose lanes all discard still runs its straight-line code.
layout(r32ui, binding = 0) uniform readonly uimage2D u_heads; // ~0u: empty

void main() {
    if (imageLoad(u_heads, ivec2(gl_FragCoord.xy)).r == ~0u) discard;
}
