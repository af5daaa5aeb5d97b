// Which faces of the exact method's far influence hulls the list pass rasterizes. A convex hull
// holds the scene point p exactly where its front face lies in front of p and its back face
// behind it; either test alone gives each pixel one fragment per hull it holds, so both build the
// same lists. What they cost differs: front faces also pass where the receiver lies behind the
// hull, back faces where it lies in front of it, and which is more common depends on the scene
// and the view (measured in shadow/gpu/README.md "ExactLiPass"). The adaptive choice measures.
#pragma once

#include <cstdint>
#include <optional>

namespace penumbra::shadow {

enum class HullFaces : uint8_t { Adaptive, Front, Back };

// One light's adaptive choice: the faces whose last measured fragment count (an occlusion query
// around the draw) was lower. Each set is measured once at the start, and the set not drawn is
// drawn again every `probe_interval` frames so that a camera or caster that moves can change the
// answer. Pure bookkeeping: the pass owns the queries.
class HullFaceChooser {
public:
    explicit HullFaceChooser(uint32_t probe_interval = 30) : probe_interval_(probe_interval) {}

    // The faces to draw this frame: true for back faces. Counts a frame.
    bool next_back();
    // A fragment count measured for one set (true: back faces).
    void measured(bool back, uint64_t samples);
    // The set the measurements favour (front until both are known).
    bool favours_back() const;

private:
    uint32_t probe_interval_;
    std::optional<uint64_t> samples_[2]; // front, back
    uint32_t since_probe_ = 0;
};

} // namespace penumbra::shadow
