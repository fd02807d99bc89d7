#include "ui/imgui_layer.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "platform/platform.h"

namespace tribbles {

bool ImguiLayer::init(Platform* platform, std::string* error) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini in the current folder: every run starts alike
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark(); // tests/window/panel_test.sh finds the slider grabs by its colour
    if (!platform->ui_init()) { // headless: no panel
        ImGui::DestroyContext();
        return false;
    }
    // GLSL 330 core, the renderer's own floor (gfx/gl.h).
    if (!ImGui_ImplOpenGL3_Init("#version 330 core") || !ImGui_ImplOpenGL3_CreateDeviceObjects()) {
        *error = "Dear ImGui's OpenGL 3 renderer could not start (its GL loader found no libGL.so.1 functions)";
        platform->ui_shutdown();
        ImGui::DestroyContext();
        return false;
    }
    platform_ = platform;
    return true;
}

void ImguiLayer::begin_frame() {
    ImGui_ImplOpenGL3_NewFrame(); // device objects exist since init: no GL here
    platform_->ui_new_frame();
    ImGui::NewFrame();
}

void ImguiLayer::end_frame() {
    ImGui::Render();
    framed_ = true;
}

void ImguiLayer::draw() {
    if (!framed_) return;
    framed_ = false;
    // The backend saves and restores every piece of GL state it touches.
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImguiLayer::wants_keyboard() const { return platform_ && ImGui::GetIO().WantTextInput; }

bool ImguiLayer::any_item_active() { return ImGui::IsAnyItemActive(); }

void ImguiLayer::shutdown() {
    if (!platform_) return;
    ImGui_ImplOpenGL3_Shutdown();
    platform_->ui_shutdown();
    ImGui::DestroyContext();
    platform_ = nullptr;
}

} // namespace tribbles
