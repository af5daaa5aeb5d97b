// Internal: the one checked reader every accessor read goes through. It validates the accessor
// against its buffer view and the view against its buffer (offset + stride * count), the
// element type and component type against what the attribute allows, applies sparse
// substitution (which tinygltf 2.7 parses but does not apply), decodes normalised integers and
// optionally rejects NaN / inf. Errors name the file, the accessor index and its use.
#pragma once

#include "import_context.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace penumbra::assets::detail {

// Allowed element types (bit set).
enum TypeBits : unsigned {
    kScalar = 1u << 0,
    kVec2 = 1u << 1,
    kVec3 = 1u << 2,
    kVec4 = 1u << 3,
    kMat4 = 1u << 4,
};

// Allowed component encodings (bit set); N = normalised integer.
enum ComponentBits : unsigned {
    kF32 = 1u << 0,
    kU8 = 1u << 1,
    kU16 = 1u << 2,
    kU32 = 1u << 3,
    kU8N = 1u << 4,
    kU16N = 1u << 5,
    kI8N = 1u << 6,
    kI16N = 1u << 7,
};

inline constexpr size_t kAnyCount = std::numeric_limits<size_t>::max();

struct AccessorRules {
    std::string what;         // its use, for messages: "mesh 0 'Cube' primitive 0 POSITION"
    unsigned types = 0;       // TypeBits
    unsigned components = 0;  // ComponentBits
    size_t count = kAnyCount; // required element count
    bool finite = false;      // reject NaN / inf in float data
};

// Dense, tightly packed copy of an accessor's elements with sparse substitution applied.
struct AccessorData {
    std::vector<uint8_t> bytes;
    int component_type = 0; // TINYGLTF_COMPONENT_TYPE_*
    bool normalized = false;
    int components = 0; // per element
    size_t count = 0;
};

Result<AccessorData> read_accessor(ImportContext& ctx, int index, const AccessorRules& rules);

// count * components floats; normalised integers decoded to [0,1] / [-1,1] (glTF 3.11).
Result<std::vector<float>> read_floats(ImportContext& ctx, int index, const AccessorRules& rules);
// count * components unsigned integers (rules must allow only kU8 / kU16 / kU32).
Result<std::vector<uint32_t>> read_uints(ImportContext& ctx, int index, const AccessorRules& rules);

} // namespace penumbra::assets::detail
