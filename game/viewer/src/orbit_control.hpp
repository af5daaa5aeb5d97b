// The viewer's camera: a scene::Orbit moved by the mouse and the keys. Left drag orbits, right
// or middle drag (or Shift + left) pans, the wheel zooms; arrows orbit, Shift + arrows pan,
// + / - and Page Up / Down zoom, R or Home goes back to the framed view. Plain maths over an
// Input, so tests can drive it without a window.
#pragma once

#include "penumbra/platform/input.hpp"
#include "penumbra/scene/orbit.hpp"

namespace penumbra::viewer {

class OrbitControl {
public:
    // The framed view a reset returns to.
    void set_home(const scene::Orbit& home) { home_ = orbit_ = home; }
    void reset() { orbit_ = home_; }
    const scene::Orbit& orbit() const { return orbit_; }
    const scene::Orbit& home() const { return home_; }

    void rotate(float dyaw, float dpitch);
    // Moves the target in the view plane by a fraction of the view's height (dx right, dy up).
    void pan(float dx, float dy);
    // Steps > 0 come closer (each step 12% of the distance).
    void zoom(float steps);

    // This frame's input: `mouse` / `keys` false when the UI is using them (or the left button
    // went to a light). `height` is the window's, for pixels to angles.
    void handle(const platform::Input& in, bool mouse, bool keys, int height, double dt);

private:
    scene::Orbit home_, orbit_;
};

} // namespace penumbra::viewer
