// The checked accessor reader (see accessor.hpp). Every size is validated before it is used in
// arithmetic, so a hostile count or offset cannot overflow into an in-bounds-looking range.
#include "accessor.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

namespace penumbra::assets::detail {
namespace {

// An accessor with no buffer view is synthesised (zeros, then sparse values): cap its size so a
// hostile count cannot ask for gigabytes.
constexpr size_t kMaxSynthesisedBytes = size_t(256) << 20;
// glTF 3.6.2.4: byteStride is at most 252.
constexpr size_t kMaxStride = 252;

const char* type_name(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    case TINYGLTF_TYPE_MAT2:
        return "MAT2";
    case TINYGLTF_TYPE_MAT3:
        return "MAT3";
    case TINYGLTF_TYPE_MAT4:
        return "MAT4";
    default:
        return "unknown type";
    }
}

unsigned type_bit(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return kScalar;
    case TINYGLTF_TYPE_VEC2:
        return kVec2;
    case TINYGLTF_TYPE_VEC3:
        return kVec3;
    case TINYGLTF_TYPE_VEC4:
        return kVec4;
    case TINYGLTF_TYPE_MAT4:
        return kMat4;
    default:
        return 0; // MAT2 / MAT3 (column padding) are used by no attribute we read
    }
}

// The bit for a (component type, normalized) pair; 0 when the pair is never valid.
unsigned component_bit(int ct, bool normalized) {
    switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return kF32;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? kU8N : kU8;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalized ? kU16N : kU16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return normalized ? 0u : kU32;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return normalized ? kI8N : 0u;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalized ? kI16N : 0u;
    default:
        return 0;
    }
}

std::string component_name(int ct, bool normalized) {
    const char* base = "unknown component type";
    switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        base = "FLOAT";
        break;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
        base = "DOUBLE";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        base = "UNSIGNED_BYTE";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        base = "UNSIGNED_SHORT";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        base = "UNSIGNED_INT";
        break;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        base = "BYTE";
        break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        base = "SHORT";
        break;
    default:
        break;
    }
    return normalized && ct != TINYGLTF_COMPONENT_TYPE_FLOAT ? std::string(base) + " normalized"
                                                             : std::string(base);
}

std::string allowed_components(unsigned bits) {
    static const std::pair<unsigned, const char*> names[] = {
        {kF32, "FLOAT"},
        {kU8, "UNSIGNED_BYTE"},
        {kU16, "UNSIGNED_SHORT"},
        {kU32, "UNSIGNED_INT"},
        {kU8N, "UNSIGNED_BYTE normalized"},
        {kU16N, "UNSIGNED_SHORT normalized"},
        {kI8N, "BYTE normalized"},
        {kI16N, "SHORT normalized"},
    };
    std::string out;
    for (auto& [bit, name] : names)
        if (bits & bit) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

std::string allowed_types(unsigned bits) {
    static const std::pair<unsigned, const char*> names[] = {
        {kScalar, "SCALAR"}, {kVec2, "VEC2"}, {kVec3, "VEC3"}, {kVec4, "VEC4"}, {kMat4, "MAT4"}};
    std::string out;
    for (auto& [bit, name] : names)
        if (bits & bit) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

// The bytes of buffer view `v`, checked to lie inside its buffer.
Result<std::span<const uint8_t>> view_bytes(ImportContext& ctx, int v, int accessor,
                                            const std::string& what, const char* role) {
    const auto& gm = ctx.gm;
    if (v < 0 || size_t(v) >= gm.bufferViews.size())
        return ctx.error(Errc::InvalidData,
                         "accessor {} ({}): {}buffer view {} does not exist (the file has {})",
                         accessor, what, role, v, gm.bufferViews.size());
    const tinygltf::BufferView& view = gm.bufferViews[size_t(v)];
    if (view.buffer < 0 || size_t(view.buffer) >= gm.buffers.size())
        return ctx.error(Errc::InvalidData,
                         "buffer view {} (accessor {}, {}) refers to buffer {}, which does not "
                         "exist (the file has {})",
                         v, accessor, what, view.buffer, gm.buffers.size());
    const std::vector<uint8_t>& data = gm.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        return ctx.error(Errc::OutOfBounds,
                         "buffer view {} (accessor {}, {}) is out of bounds of buffer {}: it "
                         "spans bytes [{}, {}) but the buffer has {} bytes",
                         v, accessor, what, view.buffer, view.byteOffset,
                         uint64_t(view.byteOffset) + uint64_t(view.byteLength), data.size());
    return std::span<const uint8_t>(data.data() + view.byteOffset, view.byteLength);
}

Status apply_sparse(ImportContext& ctx, int index, const tinygltf::Accessor& a,
                    const AccessorRules& rules, size_t elem, AccessorData& out) {
    const auto& sp = a.sparse;
    if (sp.count < 1 || size_t(sp.count) > out.count)
        return ctx.error(Errc::InvalidData,
                         "accessor {} ({}): sparse count {} must be between 1 and the accessor "
                         "count {}",
                         index, rules.what, sp.count, out.count);
    const size_t n = size_t(sp.count);
    const int ict = sp.indices.componentType;
    size_t isize = ict == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                   : ict == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                   : ict == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                   : 0;
    if (isize == 0)
        return ctx.error(Errc::InvalidData,
                         "accessor {} ({}): sparse indices have component type {}; allowed: "
                         "UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT",
                         index, rules.what, component_name(ict, false));
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
        return ctx.error(Errc::InvalidData, "accessor {} ({}): negative sparse byteOffset", index,
                         rules.what);

    auto iv = view_bytes(ctx, sp.indices.bufferView, index, rules.what, "sparse indices ");
    if (!iv) return iv.error();
    auto vv = view_bytes(ctx, sp.values.bufferView, index, rules.what, "sparse values ");
    if (!vv) return vv.error();
    const size_t ioff = size_t(sp.indices.byteOffset), voff = size_t(sp.values.byteOffset);
    // n <= out.count, which was bounded before allocation, so these products cannot overflow.
    if (ioff > iv->size() || n * isize > iv->size() - ioff)
        return ctx.error(Errc::OutOfBounds,
                         "accessor {} ({}): sparse indices need bytes [{}, {}) of buffer view {} "
                         "which has {} bytes",
                         index, rules.what, ioff, uint64_t(ioff) + n * isize, sp.indices.bufferView,
                         iv->size());
    if (voff > vv->size() || n * elem > vv->size() - voff)
        return ctx.error(Errc::OutOfBounds,
                         "accessor {} ({}): sparse values need bytes [{}, {}) of buffer view {} "
                         "which has {} bytes",
                         index, rules.what, voff, uint64_t(voff) + n * elem, sp.values.bufferView,
                         vv->size());

    const uint8_t* ip = iv->data() + ioff;
    const uint8_t* vp = vv->data() + voff;
    bool increasing = true;
    uint64_t previous = 0;
    for (size_t k = 0; k < n; ++k) {
        uint32_t target = 0;
        if (isize == 1) {
            target = ip[k];
        } else if (isize == 2) {
            uint16_t v;
            std::memcpy(&v, ip + 2 * k, 2);
            target = v;
        } else {
            std::memcpy(&target, ip + 4 * k, 4);
        }
        if (target >= out.count)
            return ctx.error(Errc::OutOfBounds,
                             "accessor {} ({}): sparse index {} (entry {}) is not below the "
                             "accessor count {}",
                             index, rules.what, target, k, out.count);
        if (k > 0 && target <= previous) increasing = false;
        previous = target;
        std::memcpy(out.bytes.data() + size_t(target) * elem, vp + k * elem, elem);
    }
    if (!increasing)
        ctx.warn("accessor {} ({}): sparse indices are not strictly increasing (applied in file "
                 "order)",
                 index, rules.what);
    return {};
}

} // namespace

Result<AccessorData> read_accessor(ImportContext& ctx, int index, const AccessorRules& rules) {
    const auto& gm = ctx.gm;
    if (index < 0 || size_t(index) >= gm.accessors.size())
        return ctx.error(Errc::InvalidData, "{} refers to accessor {}, but the file has {}",
                         rules.what, index, gm.accessors.size());
    const tinygltf::Accessor& a = gm.accessors[size_t(index)];

    if (!(type_bit(a.type) & rules.types))
        return ctx.error(Errc::InvalidData, "accessor {} ({}) has type {}; allowed: {}", index,
                         rules.what, type_name(a.type), allowed_types(rules.types));

    bool normalized = a.normalized && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (!(component_bit(a.componentType, normalized) & rules.components)) {
        // A viewer reads UNSIGNED_BYTE weights as normalised even when the flag is missing
        // (and joints as plain integers even when it is set): repair that, refuse the rest.
        unsigned flipped = component_bit(a.componentType, !normalized);
        if (flipped & rules.components) {
            ctx.warn("accessor {} ({}): component type {} should {}be normalized; read as {}",
                     index, rules.what, component_name(a.componentType, normalized),
                     normalized ? "not " : "", component_name(a.componentType, !normalized));
            normalized = !normalized;
        } else {
            return ctx.error(Errc::InvalidData,
                             "accessor {} ({}) has component type {}; allowed: {}", index,
                             rules.what, component_name(a.componentType, normalized),
                             allowed_components(rules.components));
        }
    }
    if (rules.count != kAnyCount && a.count != rules.count)
        return ctx.error(Errc::InvalidData, "accessor {} ({}) has {} elements, expected {}", index,
                         rules.what, a.count, rules.count);

    AccessorData out;
    out.component_type = a.componentType;
    out.normalized = normalized;
    out.components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    out.count = a.count;
    const size_t csize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    const size_t elem = csize * size_t(out.components);

    if (a.bufferView >= 0) {
        auto view = view_bytes(ctx, a.bufferView, index, rules.what, "");
        if (!view) return view.error();
        const tinygltf::BufferView& bv = gm.bufferViews[size_t(a.bufferView)];
        size_t stride = bv.byteStride == 0 ? elem : bv.byteStride;
        if (bv.byteStride != 0 && (stride < elem || stride > kMaxStride))
            return ctx.error(Errc::InvalidData,
                             "buffer view {} (accessor {}, {}) has byteStride {}; it must be "
                             "between the element size {} and {}",
                             a.bufferView, index, rules.what, bv.byteStride, elem, kMaxStride);
        const size_t len = view->size();
        // Checked in this order so that no product below can overflow: offset <= len, and every
        // element occupies at least one byte, so count <= len.
        if (out.count > 0 && (a.byteOffset > len || out.count > len ||
                              a.byteOffset + stride * (out.count - 1) + elem > len))
            return ctx.error(Errc::OutOfBounds,
                             "accessor {} ({}) is out of bounds of buffer view {}: {} elements "
                             "of {} bytes at offset {} with stride {} need more than the view's "
                             "{} bytes",
                             index, rules.what, a.bufferView, out.count, elem, a.byteOffset, stride,
                             len);
        out.bytes.resize(out.count * elem);
        const uint8_t* src = view->data() + a.byteOffset;
        if (stride == elem) {
            if (!out.bytes.empty()) std::memcpy(out.bytes.data(), src, out.bytes.size());
        } else {
            for (size_t k = 0; k < out.count; ++k)
                std::memcpy(out.bytes.data() + k * elem, src + k * stride, elem);
        }
    } else {
        // glTF 3.6.2.3: without a buffer view the accessor is zeros (then sparse values).
        if (out.count > kMaxSynthesisedBytes / std::max<size_t>(elem, 1))
            return ctx.error(Errc::InvalidData,
                             "accessor {} ({}) has no buffer view and {} elements (more than the "
                             "{} MiB an accessor without data may synthesise)",
                             index, rules.what, out.count, kMaxSynthesisedBytes >> 20);
        out.bytes.assign(out.count * elem, 0);
    }

    if (a.sparse.isSparse)
        if (auto s = apply_sparse(ctx, index, a, rules, elem, out); !s) return s.error();
    return out;
}

Result<std::vector<float>> read_floats(ImportContext& ctx, int index, const AccessorRules& rules) {
    auto data = read_accessor(ctx, index, rules);
    if (!data) return data.error();
    const AccessorData& d = *data;
    const size_t n = d.count * size_t(d.components);
    std::vector<float> out(n);
    const uint8_t* p = d.bytes.data();
    // glTF 3.11: normalised integer decoding; signed values are clamped at -1.
    switch (d.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        if (n) std::memcpy(out.data(), p, n * 4);
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        for (size_t i = 0; i < n; ++i)
            out[i] = d.normalized ? p[i] / 255.0f : float(p[i]);
        break;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        for (size_t i = 0; i < n; ++i) {
            int8_t v;
            std::memcpy(&v, p + i, 1);
            out[i] = d.normalized ? std::max(v / 127.0f, -1.0f) : float(v);
        }
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        for (size_t i = 0; i < n; ++i) {
            uint16_t v;
            std::memcpy(&v, p + 2 * i, 2);
            out[i] = d.normalized ? v / 65535.0f : float(v);
        }
        break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        for (size_t i = 0; i < n; ++i) {
            int16_t v;
            std::memcpy(&v, p + 2 * i, 2);
            out[i] = d.normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
        }
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        for (size_t i = 0; i < n; ++i) {
            uint32_t v;
            std::memcpy(&v, p + 4 * i, 4);
            out[i] = float(v);
        }
        break;
    default:
        PENUMBRA_CHECK(false, "read_floats: rules allowed a component type it cannot decode");
    }
    if (rules.finite)
        for (size_t i = 0; i < n; ++i)
            if (!std::isfinite(out[i]))
                return ctx.error(Errc::InvalidData,
                                 "accessor {} ({}) has a non-finite value ({}) in element {}",
                                 index, rules.what, out[i], i / size_t(d.components));
    return out;
}

Result<std::vector<uint32_t>> read_uints(ImportContext& ctx, int index,
                                         const AccessorRules& rules) {
    PENUMBRA_CHECK((rules.components & ~(kU8 | kU16 | kU32)) == 0,
                   "read_uints: rules may allow only unsigned integer components");
    auto data = read_accessor(ctx, index, rules);
    if (!data) return data.error();
    const AccessorData& d = *data;
    const size_t n = d.count * size_t(d.components);
    std::vector<uint32_t> out(n);
    const uint8_t* p = d.bytes.data();
    switch (d.component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        for (size_t i = 0; i < n; ++i)
            out[i] = p[i];
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        for (size_t i = 0; i < n; ++i) {
            uint16_t v;
            std::memcpy(&v, p + 2 * i, 2);
            out[i] = v;
        }
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        if (n) std::memcpy(out.data(), p, n * 4);
        break;
    default:
        PENUMBRA_CHECK(false, "read_uints: unexpected component type");
    }
    return out;
}

} // namespace penumbra::assets::detail
