// A draw list handed to ImGui's OpenGL3 backend as the only list of a frame, on an offscreen target.
#include "offscreen_draw.hpp"

#include <backends/imgui_impl_opengl3.h>

#include "gl_api.hpp"
#include "offscreen_target.hpp"

namespace kinelab {

Image drawOffscreen(int width, int height, const std::function<void(ImDrawList&)>& paint) {
  const ImVec2 size(static_cast<float>(width), static_cast<float>(height));
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  list.PushClipRect(ImVec2(0.0f, 0.0f), size);
  paint(list);
  ImDrawList* lists[] = {&list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list.VtxBuffer.Size;
  data.TotalIdxCount = list.IdxBuffer.Size;
  data.DisplayPos = ImVec2(0.0f, 0.0f);
  data.DisplaySize = size;
  data.FramebufferScale = ImVec2(1.0f, 1.0f);
  OffscreenTarget target(width, height, 1);
  target.bind();
  glViewport(0, 0, width, height);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  return readFramebuffer(target.framebuffer(), width, height);
}

}  // namespace kinelab
