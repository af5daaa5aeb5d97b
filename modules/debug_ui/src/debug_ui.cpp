#include "penumbra/debug_ui/debug_ui.hpp"

#include "penumbra/core/log.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace penumbra::debug_ui {

Result<std::unique_ptr<DebugUi>> DebugUi::create(GLFWwindow* window,
                                                 const DebugUiOptions& options) {
    if (ImGui::GetCurrentContext())
        return Error::make(Errc::InvalidArgument, "debug_ui: an ImGui context already exists");
    std::unique_ptr<DebugUi> ui(new DebugUi());
    ui->window_ = window;
    IMGUI_CHECKVERSION();
    ui->context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    if (!options.ini_file) io.IniFilename = nullptr;
    io.FontGlobalScale = options.font_scale;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.82f;
    if (window) {
        if (!ImGui_ImplGlfw_InitForOpenGL(window, options.install_callbacks))
            return Error::make(Errc::ContextUnavailable, "debug_ui: ImGui GLFW backend failed");
        ui->glfw_backend_ = true;
    }
    if (!ImGui_ImplOpenGL3_Init("#version 450 core"))
        return Error::make(Errc::ContextUnavailable, "debug_ui: ImGui OpenGL3 backend failed");
    ui->gl_backend_ = true;
    log::debug("debug_ui", "ImGui {} ({})", IMGUI_VERSION, window ? "window" : "headless");
    return ui;
}

DebugUi::~DebugUi() {
    if (in_frame_) ImGui::EndFrame();
    if (gl_backend_) ImGui_ImplOpenGL3_Shutdown();
    if (glfw_backend_) ImGui_ImplGlfw_Shutdown();
    if (context_) ImGui::DestroyContext(context_);
}

void DebugUi::begin_frame(int width, int height, double dt) {
    ImGui_ImplOpenGL3_NewFrame();
    if (glfw_backend_) ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!glfw_backend_) {
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = dt > 0.0 ? float(dt) : 1.0f / 60.0f;
    }
    ImGui::NewFrame();
    in_frame_ = true;
}

void DebugUi::end_frame() {
    if (!in_frame_) return;
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    in_frame_ = false;
}

bool DebugUi::wants_keyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}
bool DebugUi::wants_mouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}

} // namespace penumbra::debug_ui
