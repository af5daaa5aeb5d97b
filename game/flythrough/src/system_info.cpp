#include "system_info.hpp"

#include "penumbra/gpu/gl.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#ifndef PENUMBRA_GIT_REVISION
#define PENUMBRA_GIT_REVISION ""
#endif
#ifndef PENUMBRA_BUILD_TYPE
#define PENUMBRA_BUILD_TYPE ""
#endif
#ifndef PENUMBRA_SOURCE_DIR
#define PENUMBRA_SOURCE_DIR "."
#endif

namespace penumbra::flythrough {

namespace {

std::string gl_string(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "";
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            auto colon = line.find(':');
            if (colon != std::string::npos) {
                std::string v = line.substr(colon + 1);
                v.erase(0, v.find_first_not_of(' '));
                return v;
            }
        }
    return "unknown";
}

// The checkout's revision now (git at run time), else the one baked in at configure time.
std::string git_revision() {
    std::string cmd =
        std::string("git -C '") + PENUMBRA_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[128];
        while (fgets(buf, sizeof buf, p))
            out += buf;
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r'))
        out.pop_back();
    if (!out.empty()) return out;
    std::string baked = PENUMBRA_GIT_REVISION;
    return baked.empty() ? "unknown" : baked + " (configure time)";
}

} // namespace

std::string mesa_version_of(const std::string& gl_version) {
    auto at = gl_version.find("Mesa");
    if (at == std::string::npos) return "";
    auto end = gl_version.find_first_of(" ", gl_version.find_first_of(" ", at) + 1);
    return gl_version.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

SystemInfo query_system_info() {
    SystemInfo s;
    s.renderer = gl_string(GL_RENDERER);
    s.gl_version = gl_string(GL_VERSION);
    s.mesa_version = mesa_version_of(s.gl_version);
    s.cpu = cpu_model();
    s.cpu_threads = int(std::thread::hardware_concurrency());
    s.build_type = PENUMBRA_BUILD_TYPE;
    if (s.build_type.empty()) s.build_type = "unknown";
    s.git_revision = git_revision();
    std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    s.date = buf;
    return s;
}

} // namespace penumbra::flythrough
