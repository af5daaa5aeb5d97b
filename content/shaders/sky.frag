#version 450 core
// The backdrop where no geometry was drawn (depth still at its clear value, 0): a vertical
// gradient from the ground colour below the horizon through the horizon to the zenith, and, when
// asked, stars: one candidate per cell of a direction grid, a round dot about a pixel wide. Linear
// output; the sRGB framebuffer encodes it.
#include "frame.glsl"

layout(location = 0) out vec4 o_color;

uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_nadir;
uniform float u_stars; // fraction of cells holding a star (0: none)

float hash(vec3 p) {
    p = fract(p * vec3(0.1031, 0.1030, 0.0973));
    p += dot(p, p.yxz + 33.33);
    return fract((p.x + p.y) * p.z);
}

void main() {
    vec3 d = normalize(world_from_depth(gl_FragCoord.xy, 0.5) - u_camera_pos.xyz);
    float h = d.y;
    vec3 c = h >= 0.0 ? mix(u_horizon, u_zenith, sqrt(h)) : mix(u_horizon, u_nadir, sqrt(-h));
    if (u_stars > 0.0 && h > 0.0) {
        const float cells = 160.0;
        vec3 cell = floor(d * cells);
        if (hash(cell) < u_stars) {
            vec3 jitter = vec3(hash(cell + 1.0), hash(cell + 2.0), hash(cell + 3.0));
            vec3 star = normalize((cell + 0.2 + 0.6 * jitter) / cells);
            float px = 1.6 * u_viewport.w * 2.0; // about a pixel and a half, in radians at 1 rad fov
            float b = smoothstep(px, 0.0, length(d - star)) * (0.25 + 0.75 * hash(cell + 4.0));
            c += vec3(0.8, 0.85, 1.0) * b * smoothstep(0.0, 0.2, h);
        }
    }
    o_color = vec4(c, 1.0);
}
