// Shader source assembly without GL: includes, guards, cycles, defines, #line mapping, logs.
#include "penumbra/core/file.hpp"
#include "penumbra/gpu/shader_source.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <string>

namespace penumbra::gpu {
namespace {
namespace fs = std::filesystem;

void write(const fs::path& p, std::string_view text) {
    fs::create_directories(p.parent_path());
    ASSERT_TRUE(file::write_text(p, text));
}

// The line of the expanded text that contains `needle` (1-based), and the #line state there:
// which source string and which original line the compiler would report.
struct Where {
    int string = -1;
    int line = -1;
};
Where locate(const std::string& text, std::string_view needle) {
    int cur_string = 0, cur_line = 0; // before `#line`, after #version: compiler's own count
    size_t pos = 0;
    int physical = 0;
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        const std::string_view line(text.data() + pos, end - pos);
        ++physical;
        if (line.rfind("#line ", 0) == 0) {
            int l = 0, s = 0;
            std::sscanf(std::string(line).c_str(), "#line %d %d", &l, &s);
            cur_line = l % kShaderLineStride;
            cur_string = s;
            EXPECT_EQ(l / kShaderLineStride, s) << "the line number names the file too";
        } else {
            if (line.find(needle) != std::string_view::npos) return {cur_string, cur_line};
            ++cur_line;
        }
        pos = end + 1;
    }
    return {};
}

TEST(ShaderSource, StageFromExtension) {
    EXPECT_EQ(stage_from_path("a.vert"), ShaderStage::Vertex);
    EXPECT_EQ(stage_from_path("dir/a.frag"), ShaderStage::Fragment);
    EXPECT_EQ(stage_from_path("a.geom"), ShaderStage::Geometry);
    EXPECT_EQ(stage_from_path("a.comp"), ShaderStage::Compute);
    EXPECT_EQ(stage_from_path("a.tesc"), ShaderStage::TessControl);
    EXPECT_EQ(stage_from_path("a.tese"), ShaderStage::TessEvaluation);
    EXPECT_EQ(stage_from_path("a.frag.glsl"), ShaderStage::Fragment);
    EXPECT_FALSE(stage_from_path("common.glsl"));
    EXPECT_FALSE(stage_from_path("a.txt"));
}

TEST(ShaderSource, VersionFirstThenDefinesAndLines) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag", "// header comment\n#version 450 core\nvoid main() { MARK_A; }\n");
    PreprocessOptions opt;
    opt.defines = {"FOO", "BAR 2", "BAZ=3"};
    auto src = preprocess_shader(dir / "a.frag", opt);
    ASSERT_TRUE(src) << src.error().message;
    EXPECT_EQ(src->text.rfind("#version 450 core\n", 0), 0u) << src->text;
    EXPECT_NE(src->text.find("#define FOO \n"), std::string::npos);
    EXPECT_NE(src->text.find("#define BAR 2\n"), std::string::npos);
    EXPECT_NE(src->text.find("#define BAZ 3\n"), std::string::npos);
    ASSERT_EQ(src->files.size(), 1u);
    EXPECT_EQ(src->files[0], fs::weakly_canonical(dir / "a.frag"));
    const Where w = locate(src->text, "MARK_A");
    EXPECT_EQ(w.string, 0);
    EXPECT_EQ(w.line, 3);
    // Only one #version in the output.
    EXPECT_EQ(src->text.find("#version", 1), std::string::npos);
}

TEST(ShaderSource, BadDefineName) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag", "#version 450\nvoid main() {}\n");
    PreprocessOptions opt;
    opt.defines = {"2BAD"};
    auto src = preprocess_shader(dir / "a.frag", opt);
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::InvalidArgument);
}

TEST(ShaderSource, IncludesKeepOriginalLines) {
    const fs::path dir = test::scratch_dir();
    write(dir / "lib" / "common.glsl",
          "#pragma once\n// common\nfloat common_fn() { return 1.0; } // MARK_C\n");
    write(dir / "inc" / "light.glsl",
          "#pragma once\n#include \"common.glsl\"\n\nfloat light() { MARK_L; }\n");
    write(dir / "main.frag", "#version 450\n#include \"inc/light.glsl\"\n#include "
                             "\"inc/light.glsl\"\nvoid main() { MARK_M; }\n");
    PreprocessOptions opt;
    opt.search_dirs = {dir / "lib"}; // common.glsl is found through the search dirs
    std::vector<fs::path> seen;
    auto src = preprocess_shader(dir / "main.frag", opt, &seen);
    ASSERT_TRUE(src) << src.error().message;
    ASSERT_EQ(src->files.size(), 3u);
    EXPECT_EQ(src->files[1].filename(), "light.glsl");
    EXPECT_EQ(src->files[2].filename(), "common.glsl");
    EXPECT_EQ(seen.size(), 3u);

    Where m = locate(src->text, "MARK_M"), l = locate(src->text, "MARK_L"),
          c = locate(src->text, "MARK_C");
    EXPECT_EQ(m.string, 0);
    EXPECT_EQ(m.line, 4);
    EXPECT_EQ(l.string, 1);
    EXPECT_EQ(l.line, 4);
    EXPECT_EQ(c.string, 2);
    EXPECT_EQ(c.line, 3);
    // #pragma once: the second include of light.glsl adds nothing.
    size_t first = src->text.find("MARK_L");
    EXPECT_EQ(src->text.find("MARK_L", first + 1), std::string::npos);
    EXPECT_EQ(src->text.find("#pragma once"), std::string::npos);
}

TEST(ShaderSource, IncludeRelativeToIncluderBeforeSearchDirs) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a" / "x.glsl", "// MARK_NEAR\n");
    write(dir / "lib" / "x.glsl", "// MARK_FAR\n");
    write(dir / "a" / "main.vert", "#version 450\n#include \"x.glsl\"\nvoid main() {}\n");
    PreprocessOptions opt;
    opt.search_dirs = {dir / "lib"};
    auto src = preprocess_shader(dir / "a" / "main.vert", opt);
    ASSERT_TRUE(src) << src.error().message;
    EXPECT_NE(src->text.find("MARK_NEAR"), std::string::npos);
    EXPECT_EQ(src->text.find("MARK_FAR"), std::string::npos);
}

TEST(ShaderSource, CycleIsReported) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.glsl", "#include \"b.glsl\"\n");
    write(dir / "b.glsl", "\n\n#include \"a.glsl\"\n");
    write(dir / "main.frag", "#version 450\n#include \"a.glsl\"\n");
    auto src = preprocess_shader(dir / "main.frag", {});
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::IncludeError);
    EXPECT_NE(src.error().message.find("b.glsl:3"), std::string::npos) << src.error().message;
    EXPECT_NE(src.error().message.find("cycle"), std::string::npos);
    EXPECT_NE(src.error().message.find("a.glsl -> b.glsl -> a.glsl"), std::string::npos)
        << src.error().message;
}

TEST(ShaderSource, PragmaOnceBreaksACycle) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.glsl", "#pragma once\n#include \"b.glsl\"\n// MARK_A\n");
    write(dir / "b.glsl", "#pragma once\n#include \"a.glsl\"\n// MARK_B\n");
    write(dir / "main.frag", "#version 450\n#include \"a.glsl\"\nvoid main() {}\n");
    auto src = preprocess_shader(dir / "main.frag", {});
    ASSERT_TRUE(src) << src.error().message;
    EXPECT_NE(src->text.find("MARK_A"), std::string::npos);
    EXPECT_NE(src->text.find("MARK_B"), std::string::npos);
}

TEST(ShaderSource, MissingIncludeNamesIncluderAndLine) {
    const fs::path dir = test::scratch_dir();
    write(dir / "main.frag", "#version 450\n\n#include \"nowhere.glsl\"\n");
    std::vector<fs::path> seen;
    auto src = preprocess_shader(dir / "main.frag", {}, &seen);
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::FileNotFound);
    EXPECT_NE(src.error().message.find("main.frag:3"), std::string::npos) << src.error().message;
    EXPECT_NE(src.error().message.find("nowhere.glsl"), std::string::npos);
    // The missing file is a dependency, so creating it later triggers a reload.
    EXPECT_NE(std::find(seen.begin(), seen.end(), fs::weakly_canonical(dir / "nowhere.glsl")),
              seen.end());
}

TEST(ShaderSource, MissingMainFile) {
    auto src = preprocess_shader(test::scratch_dir() / "absent.frag", {});
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::FileNotFound);
    EXPECT_NE(src.error().message.find("absent.frag"), std::string::npos);
}

TEST(ShaderSource, VersionRequiredFirst) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag", "void main() {}\n#version 450\n");
    auto src = preprocess_shader(dir / "a.frag", {});
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::ShaderCompile);
    EXPECT_NE(src.error().message.find("#version"), std::string::npos);
}

TEST(ShaderSource, VersionInIncludeIsAnError) {
    const fs::path dir = test::scratch_dir();
    write(dir / "x.glsl", "\n#version 450\n");
    write(dir / "a.frag", "#version 450\n#include \"x.glsl\"\n");
    auto src = preprocess_shader(dir / "a.frag", {});
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::IncludeError);
    EXPECT_NE(src.error().message.find("x.glsl:2"), std::string::npos) << src.error().message;
}

TEST(ShaderSource, MalformedInclude) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag", "#version 450\n#include <x.glsl>\n");
    auto src = preprocess_shader(dir / "a.frag", {});
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::IncludeError);
    EXPECT_NE(src.error().message.find("a.frag:2"), std::string::npos);
}

TEST(ShaderSource, IncludeInCommentIsIgnored) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag",
          "#version 450\n// #include \"x.glsl\"\n/*\n#include \"y.glsl\"\n*/\nvoid main() {}\n");
    auto src = preprocess_shader(dir / "a.frag", {});
    ASSERT_TRUE(src) << src.error().message;
}

TEST(ShaderSource, DepthLimit) {
    const fs::path dir = test::scratch_dir();
    write(dir / "a.frag", "#version 450\n#include \"d1.glsl\"\n");
    for (int i = 1; i <= 5; ++i)
        write(dir / fmt::format("d{}.glsl", i), fmt::format("#include \"d{}.glsl\"\n", i + 1));
    write(dir / "d6.glsl", "\n");
    PreprocessOptions opt;
    opt.max_include_depth = 3;
    auto src = preprocess_shader(dir / "a.frag", opt);
    ASSERT_FALSE(src);
    EXPECT_EQ(src.error().code, Errc::IncludeError);
    opt.max_include_depth = 6;
    EXPECT_TRUE(preprocess_shader(dir / "a.frag", opt));
}

TEST(ShaderSource, MapsMesaNvidiaAndAmdLogs) {
    const std::vector<fs::path> files{"/s/main.frag", "/s/inc/light.glsl"};
    const std::string log = "0:12(5): error: `foo' undeclared\n"
                            "1:4(10): warning: unused\n"
                            "1(7) : error C0000: syntax error\n"
                            "ERROR: 1:9: 'x' : undeclared identifier\n"
                            "error: linking failed\n"
                            "7:1(1): error: unknown string\n";
    const std::string out = map_shader_log(log, files, 0); // trust the source-string number
    EXPECT_NE(out.find("/s/main.frag:12: error: `foo' undeclared"), std::string::npos) << out;
    EXPECT_NE(out.find("/s/inc/light.glsl:4: warning: unused"), std::string::npos) << out;
    EXPECT_NE(out.find("/s/inc/light.glsl:7: error C0000: syntax error"), std::string::npos) << out;
    EXPECT_NE(out.find("/s/inc/light.glsl:9: error: 'x' : undeclared identifier"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("error: linking failed"), std::string::npos);
    EXPECT_NE(out.find("7:1(1): error: unknown string"), std::string::npos); // kept as is
}

TEST(ShaderSource, MapsByLineStrideWhenTheSourceNumberIsWrong) {
    // Mesa reports some errors inside an include with source 0 but the right (offset) line.
    const std::vector<fs::path> files{"/s/main.frag", "/s/inc/light.glsl"};
    const std::string out = map_shader_log("0:100004(25): error: `x' undeclared\n"
                                           "1:100007(2): error: y\n0:12(5): error: z",
                                           files);
    EXPECT_NE(out.find("/s/inc/light.glsl:4: error: `x' undeclared"), std::string::npos) << out;
    EXPECT_NE(out.find("/s/inc/light.glsl:7: error: y"), std::string::npos) << out;
    EXPECT_NE(out.find("/s/main.frag:12: error: z"), std::string::npos) << out;
}

} // namespace
} // namespace penumbra::gpu
