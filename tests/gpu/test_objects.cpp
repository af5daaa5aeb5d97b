// RAII GL objects: ownership moves, deletion, storage, uploads and read-back, completeness.
#include "gpu/gl_fixture.hpp"
#include "penumbra/core/check.hpp"
#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/program.hpp"
#include "penumbra/gpu/query.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"

#include <array>
#include <cstring>
#include <numeric>
#include <vector>

namespace penumbra::gpu {
namespace {

using GpuObjects = test::GlTest;

TEST_F(GpuObjects, BufferMoveTransfersOwnershipAndDeletesOnce) {
    std::vector<float> data{1, 2, 3, 4};
    Buffer a = Buffer::create(std::span<const float>(data));
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    EXPECT_TRUE(glIsBuffer(id));
    EXPECT_EQ(a.size(), 16u);

    Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u); // NOLINT(bugprone-use-after-move): moved-from is empty by contract
    EXPECT_EQ(b.id(), id);
    Buffer c;
    c = std::move(b);
    EXPECT_EQ(c.id(), id);
    EXPECT_TRUE(glIsBuffer(id));
    c = Buffer(); // deletes
    EXPECT_FALSE(glIsBuffer(id));
}

TEST_F(GpuObjects, BufferUpdateAndReadBack) {
    Buffer b = Buffer::create(32);
    std::array<uint32_t, 8> in{};
    std::iota(in.begin(), in.end(), 10u);
    b.update(0, std::span<const uint32_t>(in));
    const std::array<uint32_t, 2> patch{99, 98};
    b.update(8, std::span<const uint32_t>(patch));
    std::array<uint32_t, 8> out{};
    b.read(0, std::as_writable_bytes(std::span(out)));
    EXPECT_EQ(out[0], 10u);
    EXPECT_EQ(out[1], 11u);
    EXPECT_EQ(out[2], 99u);
    EXPECT_EQ(out[3], 98u);
    EXPECT_EQ(out[7], 17u);
    // Past the end is a programmer error.
    EXPECT_THROW(b.update(28, std::span<const uint32_t>(patch)), ContractViolation);
    b.clear_zero();
    b.read(0, std::as_writable_bytes(std::span(out)));
    EXPECT_EQ(out[3], 0u);
}

TEST_F(GpuObjects, BufferEnsureCapacityGrows) {
    Buffer b;
    EXPECT_TRUE(b.ensure_capacity(100));
    EXPECT_GE(b.size(), 100u);
    const GLuint id = b.id();
    EXPECT_FALSE(b.ensure_capacity(50));
    EXPECT_EQ(b.id(), id);
    EXPECT_TRUE(b.ensure_capacity(120));
    EXPECT_GE(b.size(), 150u); // grows by at least 1.5x
}

TEST_F(GpuObjects, StaticBufferRejectsUpdate) {
    const std::array<float, 2> d{1, 2};
    Buffer b = Buffer::create(8, d.data(), 0);
    EXPECT_THROW(b.update(0, std::span<const float>(d)), ContractViolation);
}

TEST_F(GpuObjects, Texture2DUploadReadBack) {
    Texture t = Texture::create_2d(GL_RGBA8, 4, 2);
    EXPECT_EQ(t.target(), GLenum(GL_TEXTURE_2D));
    EXPECT_EQ(t.width(), 4);
    EXPECT_EQ(t.height(), 2);
    std::vector<uint8_t> px(4 * 2 * 4);
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = uint8_t(i * 7);
    t.upload(px.data(), GL_RGBA, GL_UNSIGNED_BYTE);
    EXPECT_EQ(t.read(GL_RGBA, GL_UNSIGNED_BYTE), px);
    // RGB8 rows of 3 bytes: alignment 1 must hold on both paths.
    Texture rgb = Texture::create_2d(GL_RGB8, 3, 3);
    std::vector<uint8_t> p3(27);
    for (size_t i = 0; i < p3.size(); ++i)
        p3[i] = uint8_t(200 - i);
    rgb.upload(p3.data(), GL_RGB, GL_UNSIGNED_BYTE);
    EXPECT_EQ(rgb.read(GL_RGB, GL_UNSIGNED_BYTE), p3);
}

TEST_F(GpuObjects, TextureArrayLayersAndMips) {
    Texture t = Texture::create_2d_array(GL_R32F, 8, 8, 3, 0);
    EXPECT_EQ(t.levels(), 4);
    EXPECT_EQ(t.layers(), 3);
    std::vector<float> layer(64, 2.5f);
    t.upload(layer.data(), GL_RED, GL_FLOAT, 0, 1);
    auto bytes = t.read(GL_RED, GL_FLOAT);
    ASSERT_EQ(bytes.size(), 3u * 64u * sizeof(float));
    float v[3];
    std::memcpy(&v[0], bytes.data(), 4);
    std::memcpy(&v[1], bytes.data() + 64 * 4, 4);
    std::memcpy(&v[2], bytes.data() + 128 * 4, 4);
    EXPECT_EQ(v[1], 2.5f);
    EXPECT_THROW(t.upload(layer.data(), GL_RED, GL_FLOAT, 0, 3), ContractViolation);
    EXPECT_THROW(Texture::create(GL_TEXTURE_2D, GL_RGBA8, 4, 4, 2), ContractViolation);
}

TEST_F(GpuObjects, FramebufferCompleteClearsAndReads) {
    Texture color = Texture::create_2d(GL_RGBA8, 8, 4);
    Texture li = Texture::create_2d(GL_R16I, 8, 4); // the LI buffer's kind: signed 16 bit
    Texture depth = Texture::create_2d(GL_DEPTH_COMPONENT32F, 8, 4);
    Framebuffer fb = Framebuffer::create();
    fb.attach_color(0, color);
    fb.attach_color(1, li);
    fb.attach_depth(depth);
    ASSERT_TRUE(fb.check()) << fb.check().error().message;
    EXPECT_EQ(fb.width(), 8);
    EXPECT_EQ(fb.height(), 4);
    fb.clear_color(0, {1.0f, 0.0f, 0.5f, 1.0f});
    fb.clear_color_int(1, {255, 0, 0, 0});
    fb.clear_depth(0.25f);

    std::vector<uint8_t> rgba(8 * 4 * 4);
    fb.read_pixels(0, 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    EXPECT_EQ(rgba[0], 255);
    EXPECT_EQ(rgba[1], 0);
    EXPECT_NEAR(rgba[2], 128, 1);
    std::vector<int32_t> ints(8 * 4);
    fb.read_pixels(1, 0, 0, 8, 4, GL_RED_INTEGER, GL_INT, ints.data());
    EXPECT_EQ(ints[5], 255);
    std::vector<float> d(8 * 4);
    fb.read_pixels(-1, 0, 0, 8, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    EXPECT_FLOAT_EQ(d[31], 0.25f);
    Framebuffer::bind_default();
}

TEST_F(GpuObjects, FramebufferLayerAttachment) {
    Texture arr = Texture::create_2d_array(GL_R32F, 4, 4, 2);
    Framebuffer fb = Framebuffer::create();
    fb.attach_color_layer(0, arr, 1);
    ASSERT_TRUE(fb.check());
    fb.clear_color(0, glm::vec4(7.0f));
    auto bytes = arr.read(GL_RED, GL_FLOAT);
    float l0 = -1, l1 = -1;
    std::memcpy(&l0, bytes.data(), 4);
    std::memcpy(&l1, bytes.data() + 16 * 4, 4);
    EXPECT_NE(l0, 7.0f);
    EXPECT_EQ(l1, 7.0f);
}

TEST_F(GpuObjects, IncompleteFramebufferIsAStatus) {
    Framebuffer fb = Framebuffer::create();
    Status s = fb.check(); // no attachments
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, Errc::GpuError);
    EXPECT_NE(s.error().message.find("GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"),
              std::string::npos)
        << s.error().message;
    // Sizes that differ are fine in GL 4.5; a depth texture as colour is a contract violation.
    Texture depth = Texture::create_2d(GL_DEPTH_COMPONENT32F, 4, 4);
    EXPECT_THROW(fb.attach_color(0, depth), ContractViolation);
}

TEST_F(GpuObjects, VertexArrayAndOcclusionQuery) {
    // Draw two triangles (a quad) over a 4×4 target and count samples with a query.
    const std::array<float, 12> quad{-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    Buffer vb = Buffer::create(std::span<const float>(quad));
    VertexArray va = VertexArray::create();
    va.attribute(0, 0, 2, GL_FLOAT);
    va.vertex_buffer(0, vb, 0, 2 * sizeof(float));

    const char* vs = "#version 450\nlayout(location=0) in vec2 p;\n"
                     "void main(){ gl_Position = vec4(p,0,1); }\n";
    const char* fs = "#version 450\nuniform vec4 u_color;\nout vec4 c;\n"
                     "void main(){ c = u_color; }\n";
    auto compile = [](GLenum type, const char* src) {
        GLuint s = glCreateShader(type);
        glShaderSource(s, 1, &src, nullptr);
        glCompileShader(s);
        return s;
    };
    GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    Program prog = Program::adopt(glCreateProgram());
    glAttachShader(prog.id(), v);
    glAttachShader(prog.id(), f);
    glLinkProgram(prog.id());
    glDeleteShader(v);
    glDeleteShader(f);
    EXPECT_GE(prog.uniform("u_color"), 0);
    EXPECT_EQ(prog.uniform("u_color"), prog.uniform("u_color")); // cached
    EXPECT_EQ(prog.uniform("absent"), -1);
    prog.set("u_color", glm::vec4(0, 1, 0, 1));
    prog.set("absent", 1.0f); // a no-op, not an error

    Texture color = Texture::create_2d(GL_RGBA8, 4, 4);
    Framebuffer fb = Framebuffer::create();
    fb.attach_color(0, color);
    fb.bind_and_viewport();
    fb.clear_color(0, glm::vec4(0));
    Query q = Query::create(GL_SAMPLES_PASSED);
    EXPECT_FALSE(q.try_result()); // never issued
    prog.use();
    va.bind();
    q.begin();
    glDrawArrays(GL_TRIANGLES, 0, 6);
    q.end();
    EXPECT_EQ(q.result(), 16u);
    auto px = color.read(GL_RGBA, GL_UNSIGNED_BYTE);
    EXPECT_EQ(px[1], 255);
    EXPECT_EQ(px[0], 0);
    glBindVertexArray(0);
    Framebuffer::bind_default();
}

} // namespace
} // namespace penumbra::gpu
