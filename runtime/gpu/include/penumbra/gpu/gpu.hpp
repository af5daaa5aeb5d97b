// Everything in penumbra::gpu at once, for files that use most of it.
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/caps.hpp"
#include "penumbra/gpu/debug.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/gpu/pass_timer.hpp"
#include "penumbra/gpu/program.hpp"
#include "penumbra/gpu/query.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
