#include "penumbra/shadow/hull_faces.hpp"

namespace penumbra::shadow {

bool HullFaceChooser::favours_back() const {
    return samples_[0] && samples_[1] && *samples_[1] < *samples_[0];
}

bool HullFaceChooser::next_back() {
    if (!samples_[0]) return false;
    if (!samples_[1]) return true;
    const bool best = favours_back();
    if (++since_probe_ >= probe_interval_) {
        since_probe_ = 0;
        return !best; // re-measure the other set
    }
    return best;
}

void HullFaceChooser::measured(bool back, uint64_t samples) {
    samples_[back ? 1 : 0] = samples;
}

} // namespace penumbra::shadow
