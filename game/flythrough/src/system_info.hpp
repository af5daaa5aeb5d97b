// What every report states about where it was measured: GL renderer and version (the Mesa
// version is part of GL_VERSION), CPU model and cores, build type and git revision (baked in at
// configure time, `git rev-parse` at run time as a fallback).
#pragma once

#include <string>

namespace penumbra::flythrough {

struct SystemInfo {
    std::string renderer;     // GL_RENDERER
    std::string gl_version;   // GL_VERSION
    std::string mesa_version; // "Mesa x.y.z" from GL_VERSION, or "" when not Mesa
    std::string cpu;          // model name from /proc/cpuinfo
    int cpu_threads = 0;
    std::string build_type;
    std::string git_revision;
    std::string date; // UTC, ISO 8601
};

// Needs a current GL context.
SystemInfo query_system_info();

// "Mesa 22.3.6" from "4.5 (Core Profile) Mesa 22.3.6"; "" when absent.
std::string mesa_version_of(const std::string& gl_version);

} // namespace penumbra::flythrough
