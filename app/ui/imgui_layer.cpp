// Dear ImGui on the current context: its stock GLFW and OpenGL3 backends, the style and the UI scale.
#include "imgui_layer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <stdexcept>

namespace kinelab {

ImGuiLayer::ImGuiLayer(GLFWwindow* window, float scale, bool light_theme) : headless_(window == nullptr) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is ours, laid out every frame; settings live in settings.ini
  if (window && !ImGui_ImplGlfw_InitForOpenGL(window, true)) throw std::runtime_error("ImGui: GLFW backend failed to start");
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw std::runtime_error("ImGui: OpenGL3 backend failed to start");
  setStyle(scale, light_theme);
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  if (!headless_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::setStyle(float scale, bool light_theme) {
  ImGuiStyle style;
  if (light_theme) ImGui::StyleColorsLight(&style);
  else ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
  // The default font is a 13 px bitmap: scaling it keeps one font atlas (no font files needed).
  ImGui::GetIO().FontGlobalScale = scale;
}

void ImGuiLayer::newFrame(int width, int height, double dt) {
  ImGui_ImplOpenGL3_NewFrame();
  if (headless_) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = static_cast<float>(dt > 0.0 ? dt : 1.0 / 60.0);
  } else {
    ImGui_ImplGlfw_NewFrame();
  }
  ImGui::NewFrame();
}

void ImGuiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace kinelab
