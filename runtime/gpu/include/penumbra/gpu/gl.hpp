// The one way Penumbra code includes OpenGL: the glad GL 4.5 core loader (plus KHR_debug and
// ARB_clip_control). The platform Context loads the entry points when it is created.
#pragma once

#include <glad/gl.h>
