// The one test that explains a missing headless GL context: skipped with the reason on a machine
// without one, failed at length in CI (testing/requirement.hpp), where every other GL test then
// fails with one line. Where there is a context it names the renderer every GL figure is from.
#include "gpu/gl_fixture.hpp"
#include "testing/requirement.hpp"

#include <cstdio>

namespace penumbra::test {
namespace {

TEST(GlRequirement, HeadlessContextExists) {
    if (platform::Context* c = gl_context()) {
        std::printf("[ gl ] headless context: %s, %s\n", c->renderer_string().c_str(),
                    c->version_string().c_str());
        return;
    }
    const std::string& why = gl_unavailable_reason();
    if (!in_ci()) GTEST_SKIP() << "no headless GL context: " << why;
    ADD_FAILURE() << "No headless GL context could be made: " << why
                  << "\nThe GL tests render through EGL (EGL_PLATFORM_SURFACELESS_MESA) on Mesa's "
                     "llvmpipe, which scripts/bootstrap installs. CI is set, so every GL test "
                     "fails instead of skipping: a broken driver setup must not pass as a green "
                     "run.\nTo look into it: EGL_LOG_LEVEL=debug on this test, eglinfo, the "
                     "glvnd vendor files in /usr/share/glvnd/egl_vendor.d.";
}

} // namespace
} // namespace penumbra::test
