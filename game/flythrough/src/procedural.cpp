#include "procedural.hpp"

#include "penumbra/meshgen/primitives.hpp"
#include "penumbra/scene/components.hpp"

#include <cmath>

namespace penumbra::flythrough {

namespace {

void add_mesh(ecs::Registry& reg, const meshgen::Mesh& mesh, const char* name) {
    ecs::Entity e = reg.create();
    scene::WorldGeometry g;
    g.positions = mesh.positions;
    g.normals = mesh.normals;
    g.indices = mesh.indices;
    g.bounds = scene::Aabb::of(g.positions);
    reg.emplace<scene::WorldGeometry>(e, std::move(g));
    reg.emplace<scene::Name>(e, std::string(name));
}

} // namespace

size_t build_procedural_scene(ecs::Registry& reg, const ProceduralScene& desc) {
    // A UV sphere has 2 * segments * (rings - 1) triangles; segments = 2 * rings keeps it round.
    int rings = std::max(3, int(std::lround(std::sqrt(double(desc.caster_triangles) / 4.0))));
    meshgen::Mesh sphere = meshgen::uv_sphere(0.6f, 2 * rings, rings);
    add_mesh(reg, meshgen::transformed(sphere, meshgen::trs({0.0f, 1.2f, 0.0f})), "caster");
    add_mesh(reg,
             meshgen::transformed(meshgen::box({4.0f, 0.05f, 4.0f}), meshgen::trs({0, -0.05f, 0})),
             "ground");

    ecs::Entity light = reg.create();
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(0.6f, 3.5f, 0.4f, 1.0f);
    reg.emplace<scene::WorldTransform>(light, m);
    reg.emplace<scene::Name>(light, std::string("light"));
    reg.emplace<scene::SphereLight>(
        light, scene::SphereLight{glm::vec3(1.0f), 14.0f, desc.light_radius, 0.0f, 0, true});

    ecs::Entity cam = reg.create();
    glm::vec3 eye(2.6f, 2.4f, 3.2f), target(0.0f, 0.5f, 0.0f);
    glm::vec3 f = glm::normalize(target - eye);
    glm::vec3 x = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    glm::vec3 y = glm::cross(x, f);
    glm::mat4 cm(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(-f, 0), glm::vec4(eye, 1));
    reg.emplace<scene::WorldTransform>(cam, cm);
    reg.emplace<scene::Name>(cam, std::string("main"));
    assets::Camera c;
    c.yfov = 0.8f;
    c.znear = 0.05f;
    reg.emplace<scene::CameraComponent>(cam, scene::CameraComponent{c});
    return sphere.triangle_count();
}

} // namespace penumbra::flythrough
