// Include this (not <GLFW/glfw3.h> directly) for GLFW's key, button and gamepad constants: it
// includes the GL loader first and keeps GLFW from pulling in system GL headers.
#pragma once

#include <glad/gl.h>
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>
