// ShaderLibrary against a real context: load, error mapping through includes, and hot reload
// through the real inotify watcher (rendering continues with the last good program).
#include "gpu/gl_fixture.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "testing/paths.hpp"

#include <array>
#include <thread>

namespace penumbra::gpu {
namespace {
namespace fs = std::filesystem;

constexpr const char* kFullscreenVs = R"(#version 450 core
// A triangle covering the viewport, from gl_VertexID alone.
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

std::string frag(const char* color) {
    return std::string("#version 450 core\n#include \"color.glsl\"\nout vec4 o;\n"
                       "void main() { o = ") +
           color + "; }\n";
}

class ShaderLib : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        if (!gl_ready()) return;
        dir_ = test::scratch_dir();
        write("fullscreen.vert", kFullscreenVs);
        write("color.glsl", "#pragma once\nconst vec4 RED = vec4(1, 0, 0, 1);\n"
                            "const vec4 BLUE = vec4(0, 0, 1, 1);\n");
        target_ = Texture::create_2d(GL_RGBA8, 8, 8);
        fb_ = Framebuffer::create();
        fb_.attach_color(0, target_);
        vao_ = VertexArray::create();
    }
    void write(const fs::path& rel, std::string_view text) {
        fs::create_directories((dir_ / rel).parent_path());
        ASSERT_TRUE(file::write_text(dir_ / rel, text));
    }
    // Draws one full-screen triangle with the library's current program; returns pixel (3,3).
    std::array<uint8_t, 4> draw(const ShaderLibrary& lib, ProgramHandle h) {
        fb_.bind_and_viewport();
        fb_.clear_color(0, glm::vec4(0));
        lib.get(h).use();
        vao_.bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::array<uint8_t, 4> px{};
        fb_.read_pixels(0, 3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        Framebuffer::bind_default();
        return px;
    }
    // Polls until the program's generation or error changes (the watcher's debounce passes).
    void poll_until(ShaderLibrary& lib, ProgramHandle h, uint64_t gen, bool want_error) {
        const double deadline = now_ms() + 5000.0;
        while (now_ms() < deadline) {
            lib.poll();
            if (lib.generation(h) != gen || (want_error && lib.last_error(h))) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        ADD_FAILURE() << "no reload within 5 s";
    }

    fs::path dir_;
    Texture target_;
    Framebuffer fb_;
    VertexArray vao_;
};

TEST_F(ShaderLib, LoadsAndDraws) {
    write("solid.frag", frag("RED"));
    ShaderLibrary lib({dir_});
    auto h = lib.load("solid", {"fullscreen.vert", "solid.frag"});
    ASSERT_TRUE(h) << h.error().message;
    EXPECT_NE(lib.id(*h), 0u);
    EXPECT_EQ(lib.generation(*h), 0u);
    EXPECT_FALSE(lib.last_error(*h));
    EXPECT_EQ(lib.name(*h), "solid");
    EXPECT_EQ(lib.files(*h).size(), 3u); // vert, frag, color.glsl
    const auto px = draw(lib, *h);
    EXPECT_EQ(px[0], 255);
    EXPECT_EQ(px[2], 0);
    // The same load again is the same program; another file set under the name is an error.
    auto again = lib.load("solid", {"fullscreen.vert", "solid.frag"});
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, *h);
    auto clash = lib.load("solid", {"fullscreen.vert"});
    ASSERT_FALSE(clash);
    EXPECT_EQ(clash.error().code, Errc::InvalidArgument);
    EXPECT_EQ(lib.find("solid"), *h);
}

TEST_F(ShaderLib, DefinesPerProgram) {
    write("pick.frag", "#version 450 core\n#include \"color.glsl\"\nout vec4 o;\n"
                       "void main() {\n#ifdef USE_BLUE\n o = BLUE;\n#else\n o = RED;\n#endif\n}\n");
    ShaderLibrary lib({dir_});
    auto red = lib.load("red", {"fullscreen.vert", "pick.frag"});
    auto blue = lib.load("blue", {"fullscreen.vert", "pick.frag"}, {"USE_BLUE"});
    ASSERT_TRUE(red && blue);
    EXPECT_EQ(draw(lib, *red)[0], 255);
    EXPECT_EQ(draw(lib, *blue)[2], 255);
    EXPECT_EQ(draw(lib, *blue)[0], 0);
}

TEST_F(ShaderLib, CompileErrorInIncludeNamesTheIncludedFileAndLine) {
    write("lib/broken.glsl", "#pragma once\n\n\nfloat broken() { return undefined_thing; }\n");
    write("uses.frag", "#version 450 core\n#include \"lib/broken.glsl\"\nout vec4 o;\n"
                       "void main() { o = vec4(broken()); }\n");
    ShaderLibrary lib({dir_});
    auto h = lib.load("uses", {"fullscreen.vert", "uses.frag"});
    ASSERT_FALSE(h);
    EXPECT_EQ(h.error().code, Errc::ShaderCompile);
    const std::string expect = fs::weakly_canonical(dir_ / "lib/broken.glsl").string() + ":4:";
    EXPECT_NE(h.error().message.find(expect), std::string::npos) << h.error().message;
    EXPECT_NE(h.error().message.find("'uses'"), std::string::npos);
    // The very line that names the undeclared identifier points into the include.
    const std::string& m = h.error().message;
    const size_t at = m.find("undefined_thing");
    ASSERT_NE(at, std::string::npos) << m;
    const size_t bol = m.rfind('\n', at) + 1;
    EXPECT_EQ(m.compare(bol, expect.size(), expect), 0) << m;
}

TEST_F(ShaderLib, CompileErrorInMainFileAfterAnInclude) {
    write("late.frag", "#version 450 core\n#include \"color.glsl\"\nout vec4 o;\n"
                       "void main() {\n  o = RED;\n  o += nope;\n}\n");
    ShaderLibrary lib({dir_});
    auto h = lib.load("late", {"fullscreen.vert", "late.frag"});
    ASSERT_FALSE(h);
    const std::string expect = fs::weakly_canonical(dir_ / "late.frag").string() + ":6:";
    EXPECT_NE(h.error().message.find(expect), std::string::npos) << h.error().message;
}

TEST_F(ShaderLib, LinkAndFileErrors) {
    write("needs_input.frag", "#version 450 core\nin vec3 v_missing;\nout vec4 o;\n"
                              "void main() { o = vec4(v_missing, 1); }\n");
    write("only.frag", "#version 450 core\nout vec4 o;\nvoid main() { o = vec4(1); }\n");
    write("only2.frag", "#version 450 core\nout vec4 o;\nvoid main() { o = vec4(1); }\n");
    ShaderLibrary lib({dir_});
    auto link = lib.load("link", {"fullscreen.vert", "needs_input.frag"});
    ASSERT_FALSE(link);
    EXPECT_EQ(link.error().code, Errc::ShaderLink);
    EXPECT_NE(link.error().message.find("link"), std::string::npos);

    auto missing = lib.load("missing", {"fullscreen.vert", "absent.frag"});
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, Errc::FileNotFound);
    EXPECT_NE(missing.error().message.find("absent.frag"), std::string::npos);

    auto inc = lib.load("inc", {"fullscreen.vert", "inc_missing.frag"});
    EXPECT_FALSE(inc);
    write("inc_missing.frag", "#version 450 core\n#include \"gone.glsl\"\nvoid main() {}\n");
    auto inc2 = lib.load("inc2", {"fullscreen.vert", "inc_missing.frag"});
    ASSERT_FALSE(inc2);
    EXPECT_EQ(inc2.error().code, Errc::FileNotFound);
    EXPECT_NE(inc2.error().message.find("inc_missing.frag:2"), std::string::npos)
        << inc2.error().message;

    auto stage = lib.load("stage", {"color.glsl"});
    ASSERT_FALSE(stage);
    EXPECT_EQ(stage.error().code, Errc::InvalidArgument);
    auto twice = lib.load("twice", {"only.frag", "only2.frag"});
    ASSERT_FALSE(twice);
    EXPECT_EQ(twice.error().code, Errc::InvalidArgument);
    EXPECT_EQ(lib.size(), 0u); // failed first loads are not kept
}

TEST_F(ShaderLib, ComputeProgram) {
    write("fill.comp",
          "#version 450 core\nlayout(local_size_x = 4) in;\n"
          "layout(std430, binding = 0) buffer B { uint v[]; };\n"
          "void main() { v[gl_GlobalInvocationID.x] = gl_GlobalInvocationID.x * 3u; }\n");
    ShaderLibrary lib({dir_});
    auto h = lib.load("fill", {"fill.comp"});
    ASSERT_TRUE(h) << h.error().message;
    GLuint buf = 0;
    glCreateBuffers(1, &buf);
    glNamedBufferStorage(buf, 8 * 4, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buf);
    lib.get(*h).dispatch(2);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::array<uint32_t, 8> out{};
    glGetNamedBufferSubData(buf, 0, 32, out.data());
    glDeleteBuffers(1, &buf);
    EXPECT_EQ(out[7], 21u);
}

TEST_F(ShaderLib, ExplicitReloadChanged) {
    write("solid.frag", frag("RED"));
    ShaderLibrary lib({dir_}, ShaderLibraryOptions{.hot_reload = false});
    EXPECT_FALSE(lib.watching());
    auto h = lib.load("solid", {"fullscreen.vert", "solid.frag"});
    ASSERT_TRUE(h);
    EXPECT_EQ(lib.poll(), 0); // no watcher
    // Changing an include reloads the program that includes it.
    write("color.glsl", "#pragma once\nconst vec4 RED = vec4(0, 1, 0, 1);\n");
    EXPECT_EQ(lib.reload_changed({dir_ / "unrelated.txt"}), 0);
    EXPECT_EQ(lib.reload_changed({dir_ / "." / "color.glsl"}), 1);
    EXPECT_EQ(lib.generation(*h), 1u);
    const auto px = draw(lib, *h);
    EXPECT_EQ(px[0], 0);
    EXPECT_EQ(px[1], 255);
    EXPECT_EQ(lib.reload_all(), 1);
    EXPECT_EQ(lib.generation(*h), 2u);
}

TEST_F(ShaderLib, HotReloadThroughInotifyKeepsLastGoodProgramOnError) {
    write("live.frag", frag("RED"));
    ShaderLibrary lib({dir_});
    ASSERT_TRUE(lib.watching());
    auto h = lib.load("live", {"fullscreen.vert", "live.frag"});
    ASSERT_TRUE(h) << h.error().message;
    auto px = draw(lib, *h);
    ASSERT_EQ(px[0], 255);
    ASSERT_EQ(px[2], 0);

    // 1. Rewrite the fragment shader in place: the next frame is blue.
    write("live.frag", frag("BLUE"));
    poll_until(lib, *h, 0, false);
    EXPECT_EQ(lib.generation(*h), 1u);
    EXPECT_FALSE(lib.last_error(*h));
    px = draw(lib, *h);
    EXPECT_EQ(px[0], 0);
    EXPECT_EQ(px[2], 255);

    // 2. Break it (atomic write: temp file + rename, as many editors do): rendering continues
    // with the blue program and the error names the file and line.
    log::Capture capture;
    ASSERT_TRUE(file::write_atomic(
        dir_ / "live.frag", "#version 450 core\nout vec4 o;\n\nvoid main() { o = oops; }\n"));
    poll_until(lib, *h, 1, true);
    ASSERT_TRUE(lib.last_error(*h));
    const std::string where = fs::weakly_canonical(dir_ / "live.frag").string() + ":4:";
    EXPECT_NE(lib.last_error(*h)->find(where), std::string::npos) << *lib.last_error(*h);
    EXPECT_TRUE(capture.contains(where, log::Level::Error));
    ASSERT_EQ(lib.errors().size(), 1u);
    EXPECT_EQ(lib.generation(*h), 1u);
    EXPECT_EQ(lib.reload_failures(), 1u);
    px = draw(lib, *h);
    EXPECT_EQ(px[2], 255) << "the last good program must keep drawing";

    // 3. Fix it: the error clears.
    write("live.frag", frag("RED"));
    poll_until(lib, *h, 1, false);
    EXPECT_FALSE(lib.last_error(*h));
    EXPECT_TRUE(lib.errors().empty());
    EXPECT_EQ(draw(lib, *h)[0], 255);
}

TEST_F(ShaderLib, FixingAMissingIncludeReloads) {
    write("dep.frag", "#version 450 core\n#include \"color.glsl\"\n#include \"extra.glsl\"\n"
                      "out vec4 o;\nvoid main() { o = EXTRA; }\n");
    write("extra.glsl", "const vec4 EXTRA = vec4(1, 1, 0, 1);\n");
    ShaderLibrary lib({dir_}, ShaderLibraryOptions{.hot_reload = false});
    auto h = lib.load("dep", {"fullscreen.vert", "dep.frag"});
    ASSERT_TRUE(h) << h.error().message;
    fs::remove(dir_ / "extra.glsl");
    EXPECT_EQ(lib.reload_changed({dir_ / "dep.frag"}), 0);
    ASSERT_TRUE(lib.last_error(*h));
    EXPECT_NE(lib.last_error(*h)->find("extra.glsl"), std::string::npos);
    write("extra.glsl", "const vec4 EXTRA = vec4(0, 1, 1, 1);\n");
    EXPECT_EQ(lib.reload_changed({dir_ / "extra.glsl"}), 1);
    EXPECT_FALSE(lib.last_error(*h));
    EXPECT_EQ(draw(lib, *h)[2], 255);
}

} // namespace
} // namespace penumbra::gpu
