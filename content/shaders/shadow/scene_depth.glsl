// The scene depth at this fragment's pixel (the depth pre-pass, reversed-Z: 0 where nothing was
// drawn), for passes that depth-test against the same buffer (depth_copy.hpp). SCENE_DEPTH_FETCH
// reads the depth buffer itself: the shader must then enable
// GL_ARM_shader_framebuffer_fetch_depth_stencil before any code, may not ask for early fragment
// tests, and needs the depth test enabled (GL_ALWAYS where none is wanted). Otherwise a copy at
// unit 2 (modules/shadow/gpu/README.md has the costs).
#pragma once

#if SCENE_DEPTH_FETCH
float scene_depth() { return gl_LastFragDepthARM; }
#else
layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth
float scene_depth() { return texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r; }
#endif
