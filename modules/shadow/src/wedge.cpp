// Wedge construction [§4.1, §8, Fig. 5-7] for one closed silhouette loop, in stages:
//   prepare_outline     the loop in double, edges parallel to the light removed [§8]
//   build_elements      an element per edge and corner fans at acute vertices [Fig. 7], each
//                       with its front and back planes [§4.1]
//   build_joints        the side plane between every two consecutive elements [Fig. 5]
//   drop_empty_corners  corner elements whose cone is empty removed, their neighbours rejoined
//   build_inner_cuts    the edge wedges' cut planes opposite each fan
//   emit_wedges         float planes, GPU packing and hulls (hull.cpp)
// Geometry is computed in double (side planes come from intersections of nearly coincident
// planes) and stored in float, the precision the GPU evaluates; everything derived from the
// stored planes (reciprocals, hulls) is computed from the float values so it matches what the
// shader sees.
#include "wedge_internal.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/hull.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace penumbra::shadow {

using detail::InnerCuts;
using detail::normalize_or_zero;
using detail::WedgeElement;
using detail::WedgeJoint;
using glm::dvec3;
using glm::dvec4;

WedgeScratch::WedgeScratch() = default;
WedgeScratch::~WedgeScratch() = default;
WedgeScratch::WedgeScratch(const WedgeScratch&) = default;
WedgeScratch::WedgeScratch(WedgeScratch&&) noexcept = default;
WedgeScratch& WedgeScratch::operator=(const WedgeScratch&) = default;
WedgeScratch& WedgeScratch::operator=(WedgeScratch&&) noexcept = default;

WedgeStats& WedgeStats::operator+=(const WedgeStats& o) {
    loops += o.loops;
    loops_dropped += o.loops_dropped;
    edges_in += o.edges_in;
    parallel_removed += o.parallel_removed;
    edge_wedges += o.edge_wedges;
    corner_wedges += o.corner_wedges;
    corners_dropped += o.corners_dropped;
    crossed += o.crossed;
    side_fallbacks += o.side_fallbacks;
    dropped_non_finite += o.dropped_non_finite;
    dropped_over_budget += o.dropped_over_budget;
    hull_failures += o.hull_failures;
    hull_triangles += o.hull_triangles;
    hulls_clipped += o.hulls_clipped;
    return *this;
}

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// An edge whose direction is within this sine of its light ray is degenerate, option or not.
constexpr double kMinSine = 1e-9;
// Seen from the light, a joint turning by more than this is a fold (README.md, "Folds").
constexpr double kFoldCosine = -0.8660254037844386; // cos(150 degrees)

// The light sphere in double; a radius that is not a positive finite number is 0.
struct Light {
    dvec3 centre;
    double radius;
};

Light double_light(const ShadowLight& light) {
    const bool sphere = light.radius > 0.0f && std::isfinite(light.radius);
    return {dvec3(light.centre), sphere ? double(light.radius) : 0.0};
}

// ---------------------------------------------------------------------------------------------
// The outline [§8].

// An edge (nearly) parallel to the light ray through its midpoint, or of zero length.
bool degenerate_edge(const dvec3& p, const dvec3& q, const dvec3& centre, double min_sine) {
    const dvec3 edge = q - p;
    const double edge2 = glm::dot(edge, edge);
    if (!(edge2 > 0.0)) return true;
    const dvec3 ray = 0.5 * (p + q) - centre;
    const double ray2 = glm::dot(ray, ray);
    if (!(ray2 > 0.0)) return true;
    const dvec3 normal = glm::cross(edge, ray);
    return !(glm::dot(normal, normal) >= min_sine * min_sine * edge2 * ray2); // sin² below min²
}

// Each run of vertices linked by removed edges becomes its vertex nearest the light.
void join_removed_runs(const std::vector<dvec3>& points, const std::vector<uint8_t>& removed,
                       const dvec3& centre, std::vector<dvec3>& joined) {
    const size_t count = points.size();
    // Start at a vertex whose incoming edge is kept, so it begins a run.
    size_t start = 0;
    while (removed[(start + count - 1) % count])
        ++start;
    joined.clear();
    for (size_t k = 0; k < count;) {
        size_t nearest = (start + k) % count;
        double nearest_distance = glm::length(points[nearest] - centre);
        while (removed[(start + k) % count]) { // the run continues over a removed edge
            ++k;
            const size_t v = (start + k) % count;
            const double distance = glm::length(points[v] - centre);
            if (distance < nearest_distance) {
                nearest = v;
                nearest_distance = distance;
            }
        }
        joined.push_back(points[nearest]);
        ++k;
    }
}

// Removes degenerate edges and joins their neighbours, until none is left. False when fewer than
// 3 vertices remain.
bool remove_parallel_edges(std::vector<dvec3>& points, std::vector<dvec3>& joined,
                           std::vector<uint8_t>& removed, const dvec3& centre, double min_sine,
                           uint32_t& removed_count) {
    for (;;) {
        const size_t count = points.size();
        if (count < 3) return false;
        removed.resize(count);
        size_t removed_now = 0;
        for (size_t i = 0; i < count; ++i) {
            removed[i] =
                uint8_t(degenerate_edge(points[i], points[(i + 1) % count], centre, min_sine));
            removed_now += removed[i];
        }
        if (removed_now == 0) return true;
        removed_count += uint32_t(removed_now);
        if (removed_now == count) return false;
        join_removed_runs(points, removed, centre, joined);
        points.swap(joined);
    }
}

// The loop in double into scratch.points, without its parallel edges. False when it has a
// non-finite point or encloses nothing.
bool prepare_outline(std::span<const glm::vec3> input, const dvec3& centre,
                     const WedgeOptions& options, WedgeScratch& scratch, WedgeStats& stats) {
    scratch.points.assign(input.begin(), input.end());
    for (const dvec3& p : scratch.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            stats.dropped_non_finite += uint32_t(input.size());
            return false;
        }
    double min_sine = kMinSine;
    if (options.remove_parallel_edges)
        min_sine = std::max(min_sine, std::sin(double(options.parallel_threshold_deg) * kDegToRad));
    return remove_parallel_edges(scratch.points, scratch.joined, scratch.removed, centre, min_sine,
                                 stats.parallel_removed);
}

// ---------------------------------------------------------------------------------------------
// Elements: edges and corner fans [§4.1, Fig. 7].

WedgeElement edge_element(const std::vector<dvec3>& points, size_t i, const dvec3& centre) {
    WedgeElement el{};
    el.a = points[i];
    el.b = points[(i + 1) % points.size()];
    el.edge_dir = normalize_or_zero(el.b - el.a);
    el.quad_normal = normalize_or_zero(glm::cross(el.a - centre, el.edge_dir));
    el.kind = WedgeKind::Edge;
    return el;
}

// Which vertices get a corner fan, and how many wedges it has (WedgeOptions).
struct FanPolicy {
    bool enabled, reflex;
    uint32_t max_wedges;
    double step, min_turn, cos_min_turn;
};

FanPolicy fan_policy(const WedgeOptions& options, double radius) {
    FanPolicy policy;
    policy.enabled = options.corner_wedges && radius > 0.0 && options.corner_step_deg > 0.0f;
    policy.reflex = options.reflex_corner_wedges;
    policy.max_wedges = std::min(options.max_corner_wedges, limits::kMaxCornerWedgesPerVertex);
    policy.step = double(options.corner_step_deg) * kDegToRad;
    policy.min_turn = double(options.corner_min_turn_deg) * kDegToRad;
    policy.cos_min_turn = std::cos(policy.min_turn);
    return policy;
}

struct CornerFan {
    dvec3 axis;    // vertex -> light
    double turn;   // from the arriving quad normal to the leaving one, positive when convex
    uint32_t size; // corner wedges
};

// Whether the vertex between `in` and `out` gets a fan [Fig. 7]: a turn by at least the minimum,
// less than a fold's, convex unless reflex fans are asked for.
bool corner_fan(const FanPolicy& policy, const WedgeElement& in, const WedgeElement& out,
                const dvec3& vertex, const dvec3& centre, CornerFan& fan) {
    // Most vertices of a smooth outline are rejected by one dot product.
    const double turn_cos = glm::dot(in.quad_normal, out.quad_normal);
    if (!(policy.enabled && turn_cos < policy.cos_min_turn)) return false;
    fan.axis = normalize_or_zero(centre - vertex);
    const double turn_sin = glm::dot(glm::cross(in.quad_normal, out.quad_normal), fan.axis);
    // A reflex turn (negative) gets no fan unless asked: decided before the atan2.
    fan.turn = turn_sin < 0.0 && !policy.reflex ? 0.0 : std::atan2(turn_sin, turn_cos);
    if (!(std::abs(fan.turn) >= policy.min_turn && std::cos(fan.turn) >= kFoldCosine)) return false;
    fan.size = std::min(policy.max_wedges, uint32_t(std::abs(fan.turn) / policy.step));
    return true;
}

// An edge direction seen from the light: its unit part square to the ray, and its slope along
// the ray.
struct RaySplit {
    dvec3 across;
    double slope;
};

RaySplit split_along_ray(const dvec3& edge_dir, const dvec3& ray) {
    const double along = glm::dot(edge_dir, ray);
    const double across = glm::length(edge_dir - along * ray);
    return {normalize_or_zero(edge_dir - along * ray), across > 0.0 ? along / across : 0.0};
}

// The fan's virtual edges turn with the quad normal around the light ray through the vertex, their
// slope along the ray going from the arriving edge's to the leaving edge's (README.md, "Acute
// corners").
void append_corner_fan(const WedgeElement& in, const WedgeElement& out, const dvec3& vertex,
                       const CornerFan& fan, std::vector<WedgeElement>& elements) {
    const dvec3 ray = -fan.axis; // light -> vertex
    const RaySplit in_split = split_along_ray(in.edge_dir, ray);
    const RaySplit out_split = split_along_ray(out.edge_dir, ray);
    const dvec3 normal_perp = glm::cross(fan.axis, in.quad_normal);
    const dvec3 across_perp = glm::cross(fan.axis, in_split.across);
    for (uint32_t j = 1; j <= fan.size; ++j) {
        const double f = double(j) / double(fan.size + 1);
        const double phi = fan.turn * f;
        const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
        WedgeElement el{};
        el.a = el.b = vertex;
        el.quad_normal = normalize_or_zero(in.quad_normal * cos_phi + normal_perp * sin_phi);
        const dvec3 across = in_split.across * cos_phi + across_perp * sin_phi;
        const double slope = (1.0 - f) * in_split.slope + f * out_split.slope;
        el.edge_dir = normalize_or_zero(across + slope * ray);
        el.kind = WedgeKind::Corner;
        elements.push_back(el);
    }
}

// Front and back planes through the element's edge and c ∓ r_e·n [§4.1], with r_e = min(r, d),
// d the edge line's distance from c (README.md, "Edges whose line passes through the light
// sphere"; corner wedges' virtual edges alike).
void set_front_back(WedgeElement& el, const Light& light) {
    const dvec3 mid = 0.5 * (el.a + el.b);
    if (light.radius == 0.0) {
        el.front = dvec4(el.quad_normal, -glm::dot(el.quad_normal, mid));
        el.back = -el.front;
        return;
    }
    const double line_distance = glm::length(glm::cross(el.a - light.centre, el.edge_dir));
    const double radius = std::min(light.radius, line_distance);
    const dvec3 f = light.centre - radius * el.quad_normal;
    const dvec3 b = light.centre + radius * el.quad_normal;
    const dvec3 nf = normalize_or_zero(glm::cross(el.a - f, el.edge_dir));
    const dvec3 nb = normalize_or_zero(glm::cross(el.edge_dir, el.a - b));
    el.front = dvec4(nf, -glm::dot(nf, mid));
    el.back = dvec4(nb, -glm::dot(nb, mid));
}

// Element order: the fan at points[i] (if any), then edge i.
void build_elements(const std::vector<dvec3>& points, const Light& light, const FanPolicy& policy,
                    std::vector<WedgeElement>& elements) {
    elements.clear();
    WedgeElement arriving = edge_element(points, points.size() - 1, light.centre);
    for (size_t i = 0; i < points.size(); ++i) {
        const WedgeElement leaving = edge_element(points, i, light.centre);
        CornerFan fan;
        if (corner_fan(policy, arriving, leaving, points[i], light.centre, fan))
            append_corner_fan(arriving, leaving, points[i], fan, elements);
        elements.push_back(leaving);
        arriving = leaving;
    }
    for (WedgeElement& el : elements)
        set_front_back(el, light);
}

// ---------------------------------------------------------------------------------------------
// Joints: side planes [Fig. 5]. Radial, steered towards the paper's plane: README.md, "Side
// planes are radial".

// The radial plane through the light ray and the direction from the back planes' line to the
// front planes' line: its normal, unless it meets either edge much more obliquely than the
// bisector does.
bool steered_normal(const WedgeElement& in, const WedgeElement& out, const dvec3& ray,
                    const dvec3& in_dir, const dvec3& out_dir, const dvec3& bisector,
                    dvec3& normal) {
    dvec3 front_line = glm::cross(dvec3(in.front), dvec3(out.front));
    dvec3 back_line = glm::cross(dvec3(in.back), dvec3(out.back));
    const double front_length = glm::length(front_line);
    const double back_length = glm::length(back_line);
    if (!(front_length > detail::kLineTiny && back_length > detail::kLineTiny)) return false;
    front_line *= 1.0 / front_length;
    back_line *= 1.0 / back_length;
    // Both lines leave the vertex away from the light.
    if (glm::dot(front_line, ray) < 0.0) front_line = -front_line;
    if (glm::dot(back_line, ray) < 0.0) back_line = -back_line;
    dvec3 between = front_line - back_line;
    between -= ray * glm::dot(between, ray);
    if (!(glm::length(between) > detail::kLineTiny)) return false;
    dvec3 candidate = normalize_or_zero(glm::cross(ray, between));
    if (glm::dot(candidate, in_dir) < 0.0) candidate = -candidate;
    const double cand_in = glm::dot(candidate, in_dir), cand_out = glm::dot(candidate, out_dir);
    const double bis_in = glm::dot(bisector, in_dir), bis_out = glm::dot(bisector, out_dir);
    if (!(cand_in >= 0.5 * bis_in && cand_out * bis_out > 0.0 &&
          std::abs(cand_out) >= 0.5 * std::abs(bis_out)))
        return false;
    normal = candidate;
    return true;
}

// The side plane shared by `in` (arriving at `vertex`) and `out` (leaving it), with the side
// direction. Corner fans keep the bisector, folds take the plane square to the arriving edge
// (README.md, "Folds").
WedgeJoint side_plane(const WedgeElement& in, const WedgeElement& out, const dvec3& vertex,
                      const dvec3& centre) {
    dvec3 ray = normalize_or_zero(vertex - centre);
    if (ray == dvec3(0.0)) ray = dvec3(0, 0, 1);
    // The two edges' directions as seen from the light (projected off the ray).
    dvec3 in_dir = normalize_or_zero(in.edge_dir - ray * glm::dot(in.edge_dir, ray));
    dvec3 out_dir = normalize_or_zero(out.edge_dir - ray * glm::dot(out.edge_dir, ray));
    if (in_dir == dvec3(0.0)) in_dir = normalize_or_zero(glm::cross(in.quad_normal, ray));
    if (out_dir == dvec3(0.0)) out_dir = normalize_or_zero(glm::cross(out.quad_normal, ray));
    // The bisector plane's normal, or at a fold the arriving edge's direction.
    const bool fold = glm::dot(in_dir, out_dir) < kFoldCosine;
    dvec3 bisector = fold ? in_dir : normalize_or_zero(in_dir + out_dir);
    if (bisector == dvec3(0.0)) bisector = in_dir;

    dvec3 normal = bisector;
    const bool in_fan = in.kind == WedgeKind::Corner || out.kind == WedgeKind::Corner;
    const bool steered =
        !fold && !in_fan && steered_normal(in, out, ray, in_dir, out_dir, bisector, normal);
    if (glm::dot(normal, in_dir) < 0.0) normal = -normal; // the arriving wedge on the negative side
    WedgeJoint joint{};
    joint.fallback = !steered;
    // bisector . in_dir > 0: the arriving edge's side is negative.
    joint.bisector = dvec4(bisector, -glm::dot(bisector, vertex));
    joint.fold = fold;
    // Normally the leaving wedge lies on the positive side (its left plane is this plane
    // negated); where the outline folds back both lie on the negative side.
    joint.same_side = glm::dot(normal, out_dir) < 0.0;
    joint.plane = dvec4(normal, -glm::dot(normal, vertex));
    // The side direction [§4.1]: the quad normals' average projected into the plane.
    const dvec3 normal_sum = in.quad_normal + out.quad_normal;
    dvec3 side_dir = normalize_or_zero(normal_sum - normal * glm::dot(normal_sum, normal));
    if (side_dir == dvec3(0.0) || fold) side_dir = normalize_or_zero(glm::cross(normal, ray));
    joint.side_dir = side_dir;
    return joint;
}

// The joint between element j and the next one, at element j's end.
WedgeJoint joint_after(const std::vector<WedgeElement>& elements, size_t j, const dvec3& centre) {
    const WedgeElement& el = elements[j];
    return side_plane(el, elements[(j + 1) % elements.size()], el.b, centre);
}

void build_joints(const std::vector<WedgeElement>& elements, const dvec3& centre,
                  std::vector<WedgeJoint>& joints) {
    joints.resize(elements.size());
    for (size_t j = 0; j < elements.size(); ++j)
        joints[j] = joint_after(elements, j, centre);
}

// ---------------------------------------------------------------------------------------------
// Empty corners.

// A corner element whose cone, inside its front, back and two side planes, is empty.
bool empty_corner(const std::vector<WedgeElement>& elements, const std::vector<WedgeJoint>& joints,
                  size_t j) {
    const WedgeElement& el = elements[j];
    if (el.kind != WedgeKind::Corner) return false;
    const WedgeJoint& left = joints[(j + elements.size() - 1) % elements.size()];
    const dvec3 normals[4] = {dvec3(el.front), dvec3(el.back),
                              (left.same_side ? 1.0 : -1.0) * dvec3(left.plane),
                              dvec3(joints[j].plane)};
    detail::ConeRay rays[12];
    return detail::cone_rays(normals, rays) < 3;
}

// Drops empty corner elements and joins their neighbours directly, until every corner element
// has an interior (README.md, "Acute corners").
void drop_empty_corners(std::vector<WedgeElement>& elements, std::vector<WedgeJoint>& joints,
                        const dvec3& centre, WedgeStats& stats) {
    for (size_t j = 0; j < elements.size() && elements.size() > 2;) {
        if (!empty_corner(elements, joints, j)) {
            ++j;
            continue;
        }
        elements.erase(elements.begin() + std::ptrdiff_t(j));
        joints.erase(joints.begin() + std::ptrdiff_t(j));
        const size_t before = (j + elements.size() - 1) % elements.size();
        joints[before] = joint_after(elements, before, centre);
        ++stats.corners_dropped;
        j = before < j ? before : 0; // re-check the neighbour that got a new side plane
    }
}

// ---------------------------------------------------------------------------------------------
// Inner cuts: the edge wedges on both sides of a fan are cut at the two edges' bisector plane
// (README.md, "Acute corners").

void build_inner_cuts(const std::vector<WedgeElement>& elements, const dvec3& centre,
                      std::vector<InnerCuts>& cuts) {
    const size_t count = elements.size();
    cuts.assign(count, InnerCuts{});
    for (size_t edge = 0; edge < count; ++edge) {
        if (elements[edge].kind != WedgeKind::Edge) continue;
        size_t next_edge = (edge + 1) % count;
        if (elements[next_edge].kind != WedgeKind::Corner) continue;
        while (elements[next_edge].kind == WedgeKind::Corner && next_edge != edge)
            next_edge = (next_edge + 1) % count;
        if (next_edge == edge) continue; // a loop of corners only cannot happen; be safe
        const WedgeJoint without_fan =
            side_plane(elements[edge], elements[next_edge], elements[edge].b, centre);
        if (without_fan.fold) continue; // no inner region to share at a fold
        cuts[edge].right = without_fan.bisector;
        cuts[next_edge].left = -without_fan.bisector;
        cuts[edge].has_right = cuts[next_edge].has_left = true;
    }
}

// ---------------------------------------------------------------------------------------------
// Emission: float wedges, GPU packing, hulls.

glm::vec4 to_float(const dvec4& p) {
    return glm::vec4(p);
}

// The float wedge of an element between its two joints.
Wedge float_wedge(const WedgeElement& el, const WedgeJoint& left, const WedgeJoint& right,
                  const InnerCuts& cuts, double radius, uint32_t loop) {
    Wedge w;
    w.a = glm::vec3(el.a);
    w.b = glm::vec3(el.b);
    w.edge_dir = glm::vec3(el.edge_dir);
    w.quad_normal = glm::vec3(el.quad_normal);
    w.front = to_float(el.front);
    w.back = radius == 0.0 ? -w.front : to_float(el.back);
    const dvec3 mid = 0.5 * (el.a + el.b);
    w.quad =
        radius == 0.0 ? w.front : to_float(dvec4(el.quad_normal, -glm::dot(el.quad_normal, mid)));
    const dvec3 away = normalize_or_zero(glm::cross(el.edge_dir, el.quad_normal)); // off c
    w.edge = to_float(dvec4(-away, glm::dot(away, mid)));
    w.right = to_float(right.plane);
    // The neighbour's right plane, bit for bit: negated, or as is where the outline folds.
    w.left = left.same_side ? to_float(left.plane) : -to_float(left.plane);
    w.left_dir = glm::vec3(left.side_dir);
    w.right_dir = glm::vec3(right.side_dir);
    w.kind = el.kind;
    w.loop = loop;
    w.left_fallback = left.fallback;
    w.right_fallback = right.fallback;
    if (cuts.has_left) w.cut_left = to_float(cuts.left);
    if (cuts.has_right) w.cut_right = to_float(cuts.right);
    return w;
}

// Non-zero when a component is infinite or NaN (all exponent bits set). Integer ORs, unlike a
// chain of float tests, can be reordered and vectorised: one branch for the eleven vectors a
// wedge stores instead of one per component.
template <int N>
uint32_t non_finite_bits(const glm::vec<N, float>& v) {
    uint32_t bad = 0;
    for (int i = 0; i < N; ++i)
        bad |= uint32_t((std::bit_cast<uint32_t>(v[i]) & 0x7f800000u) == 0x7f800000u);
    return bad;
}

// Every stored vector finite and every bounding plane with a normal.
bool storable(const Wedge& w) {
    const uint32_t bad =
        non_finite_bits(w.front) | non_finite_bits(w.back) | non_finite_bits(w.left) |
        non_finite_bits(w.right) | non_finite_bits(w.quad) | non_finite_bits(w.edge) |
        non_finite_bits(w.cut_left) | non_finite_bits(w.cut_right) | non_finite_bits(w.left_dir) |
        non_finite_bits(w.right_dir) | non_finite_bits(w.edge_dir);
    return bad == 0 && glm::vec3(w.front) != glm::vec3(0.0f) &&
           glm::vec3(w.back) != glm::vec3(0.0f) && glm::vec3(w.left) != glm::vec3(0.0f) &&
           glm::vec3(w.right) != glm::vec3(0.0f);
}

float safe_recip(float x) {
    x = std::abs(x);
    return x > 1e-12f ? 1.0f / x : 1e12f;
}

// Appends a wedge's hull to the light's buffers. Sized once and written field by field: a
// GpuWedgeVertex built whole on the stack and copied costs a store-forwarding stall per vertex
// (18 % of build_loop_wedges in perf).
void append_hull(const WedgeHull& hull, uint32_t wedge, WedgeOutput& out) {
    const uint32_t base = uint32_t(out.hull_vertices.size());
    out.hull_vertices.resize(base + hull.vertex_count);
    for (uint32_t v = 0; v < hull.vertex_count; ++v) {
        out.hull_vertices[base + v].position = hull.vertices[v];
        out.hull_vertices[base + v].wedge = wedge;
    }
    const size_t first = out.hull_indices.size();
    out.hull_indices.resize(first + 3 * size_t(hull.triangle_count));
    uint32_t* idx = out.hull_indices.data() + first;
    for (uint32_t t = 0; t < hull.triangle_count; ++t)
        for (int k = 0; k < 3; ++k)
            *idx++ = base + hull.triangles[t][k];
    const size_t face0 = out.hull_faces.size();
    out.hull_faces.resize(face0 + hull.triangle_count);
    for (uint32_t t = 0; t < hull.triangle_count; ++t)
        out.hull_faces[face0 + t] = uint8_t(hull.faces[t]);
}

// Builds wedge `index`'s hull, cut to the receivers' box when asked, and appends it to `out`.
void add_hull(Wedge& w, uint32_t index, const WedgeOptions& options, WedgeOutput& out) {
    WedgeHull hull;
    if (!build_wedge_hull(w, hull)) {
        ++out.stats.hull_failures;
        return;
    }
    if (options.clip_hulls)
        out.stats.hulls_clipped +=
            uint32_t(clip_hull_to_box(hull, options.receivers_min, options.receivers_max));
    w.crossed_front = hull.crossed_front;
    w.crossed_back = hull.crossed_back;
    append_hull(hull, index, out);
    out.stats.hull_triangles += hull.triangle_count;
}

void emit_wedges(const WedgeScratch& scratch, double radius, const WedgeOptions& options,
                 WedgeOutput& out) {
    WedgeStats& stats = out.stats;
    const size_t count = scratch.elements.size();
    const uint32_t loop_index = out.loop_count;
    const size_t budget = std::min(options.max_wedges, limits::kMaxWedgesPerLight);
    bool any = false;
    for (size_t j = 0; j < count; ++j) {
        Wedge w = float_wedge(scratch.elements[j], scratch.joints[(j + count - 1) % count],
                              scratch.joints[j], scratch.cuts[j], radius, loop_index);
        if (!storable(w)) {
            ++stats.dropped_non_finite;
            continue;
        }
        if (out.wedges.size() >= budget) {
            ++stats.dropped_over_budget;
            continue;
        }
        if (options.build_hulls) add_hull(w, uint32_t(out.wedges.size()), options, out);
        stats.crossed += uint32_t(w.crossed_front || w.crossed_back);
        if (w.kind == WedgeKind::Corner)
            ++stats.corner_wedges;
        else
            ++stats.edge_wedges;
        out.gpu_wedges.push_back(pack_gpu_wedge(w));
        out.wedges.push_back(std::move(w));
        any = true;
    }
    if (any) {
        ++stats.loops;
        ++out.loop_count;
    } else {
        ++stats.loops_dropped;
    }
}

} // namespace

GpuWedge pack_gpu_wedge(const Wedge& w) {
    GpuWedge g;
    g.front = w.front;
    g.back = w.back;
    g.left = w.left;
    g.right = w.right;
    g.quad = w.quad;
    g.edge = w.edge;
    g.cut_left = w.cut_left;
    g.cut_right = w.cut_right;
    const glm::vec3 nf(w.front), nb(w.back), nl(w.left), nr(w.right);
    const glm::vec3 ld(w.left_dir), rd(w.right_dir), e(w.edge_dir);
    g.left_dir = glm::vec4(w.left_dir, safe_recip(glm::dot(nl, e)));
    g.right_dir = glm::vec4(w.right_dir, safe_recip(glm::dot(nr, e)));
    g.edge_dir = glm::vec4(w.edge_dir, float(uint32_t(w.kind)));
    g.recip = glm::vec4(safe_recip(glm::dot(nf, ld)), safe_recip(glm::dot(nb, ld)),
                        safe_recip(glm::dot(nf, rd)), safe_recip(glm::dot(nb, rd)));
    return g;
}

void build_loop_wedges(std::span<const glm::vec3> points, const ShadowLight& light,
                       const WedgeOptions& options, WedgeScratch& scratch, WedgeOutput& out) {
    out.stats.edges_in += uint32_t(points.size());
    const Light sphere = double_light(light);
    if (!prepare_outline(points, sphere.centre, options, scratch, out.stats)) {
        ++out.stats.loops_dropped;
        return;
    }
    build_elements(scratch.points, sphere, fan_policy(options, sphere.radius), scratch.elements);
    build_joints(scratch.elements, sphere.centre, scratch.joints);
    drop_empty_corners(scratch.elements, scratch.joints, sphere.centre, out.stats);
    for (const WedgeJoint& joint : scratch.joints)
        out.stats.side_fallbacks += uint32_t(joint.fallback);
    build_inner_cuts(scratch.elements, sphere.centre, scratch.cuts);
    emit_wedges(scratch, sphere.radius, options, out);
}

void build_wedges(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                  const SilhouetteLoops& loops, const ShadowLight& light,
                  const WedgeOptions& options, WedgeScratch& scratch, WedgeOutput& out) {
    PENUMBRA_CHECK(positions.size() == adjacency.vertex_count,
                   "positions do not match the adjacency's vertex count");
    for (const SilhouetteLoop& loop : loops.loops) {
        scratch.loop_points.resize(loop.count);
        for (uint32_t i = 0; i < loop.count; ++i)
            scratch.loop_points[i] =
                positions[adjacency.position_index(loops.vertices[loop.first + i])];
        build_loop_wedges(scratch.loop_points, light, options, scratch, out);
    }
}

} // namespace penumbra::shadow
