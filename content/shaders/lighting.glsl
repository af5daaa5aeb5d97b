// Blinn-Phong lighting for spherical lights; the shadow terms multiply diffuse + specular only,
// ambient is added last (paper §4).
#pragma once
#include "frame.glsl"

struct Surface {
    vec3 albedo;
    float metallic;
    float roughness;
    vec3 position;
    vec3 normal;
};

// Radiance arriving from light i (inverse-square falloff, smooth window at the range).
vec3 light_radiance(int i, vec3 p, out vec3 l) {
    vec3 d = u_light_pos_radius[i].xyz - p;
    float dist2 = max(dot(d, d), 1e-6);
    l = d * inversesqrt(dist2);
    float atten = 1.0 / dist2;
    float range = u_light_color[i].w;
    if (range > 0.0) {
        float q = dist2 / (range * range);
        float x = clamp(1.0 - q * q, 0.0, 1.0);
        atten *= x * x;
    }
    return u_light_color[i].rgb * atten;
}

// Diffuse + specular of light i at the surface (no ambient, no shadow).
vec3 shade_light(int i, Surface s, vec3 v) {
    vec3 l;
    vec3 radiance = light_radiance(i, s.position, l);
    float ndl = max(dot(s.normal, l), 0.0);
    if (ndl <= 0.0) return vec3(0.0);
    vec3 h = normalize(l + v);
    float r = clamp(s.roughness, 0.03, 1.0);
    float shininess = max(2.0 / (r * r * r * r) - 2.0, 1.0);
    vec3 f0 = mix(vec3(0.04), s.albedo, s.metallic);
    vec3 kd = s.albedo * (1.0 - s.metallic);
    // Normalised Blinn-Phong so highlights keep their energy as they sharpen.
    float spec = (shininess + 8.0) / 25.1327 * pow(max(dot(s.normal, h), 0.0), shininess);
    return radiance * ndl * (kd / 3.14159265 + f0 * spec);
}
