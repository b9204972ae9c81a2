// ImGui's window cache (imgui_window_cache.h) under a real GL context (xvfb + llvmpipe): frames
// drawn with it equal, pixel for pixel, the same frames drawn without it, while it copies the
// windows that did not change, draws again the ones that did, and redraws where a window lies
// over a live rectangle (whose pixels change every frame) or over another window.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "viewer/gl.h"  // before GLFW
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "viewer/imgui_renderer.h"

namespace hcut::view {
namespace {

constexpr int kW = 320, kH = 240;

class WindowCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(glfwInit()) << "no display (run under xvfb-run)";
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window_ = glfwCreateWindow(kW, kH, "test", nullptr, nullptr);
    ASSERT_NE(window_, nullptr);
    glfwMakeContextCurrent(window_);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    ASSERT_EQ(w, kW);
    ASSERT_EQ(h, kH);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    renderer_ = std::make_unique<ImGuiRenderer>();
    // ImGui lays new windows out in their first frames: settle before the cache sees any.
    for (int i = 0; i < 3; ++i) {
      build(1);
      render(false, glm::vec3(0.0f), glm::vec3(0.0f));
    }
  }
  void TearDown() override {
    renderer_.reset();
    if (ImGui::GetCurrentContext()) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui::DestroyContext();
    }
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  // Two windows, the second overlapping the first a little; `value` changes the first one's text.
  void build(int value) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(kW, kH);
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(200, 120), ImGuiCond_Always);
    ImGui::Begin("first", nullptr, ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("value %d", value);
    ImGui::Text("a line that stays");
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(205, 40), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(100, 80), ImGuiCond_Always);
    ImGui::Begin("second", nullptr, ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("static");
    ImGui::End();
    ImGui::Render();
  }

  // Clears to the background, fills the live box with `live_colour` (a view), draws the windows.
  std::vector<uint8_t> render(bool cached, const glm::vec3& background, const glm::vec3& live_colour) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, kW, kH);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(live_.x0, live_.y0, live_.x1 - live_.x0, live_.y1 - live_.y0);
    glClearColor(live_colour.r, live_colour.g, live_colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    WindowCacheFrame frame;
    frame.live = {live_};
    frame.background = background;
    renderer_->draw(ImGui::GetDrawData(), cached ? &frame : nullptr);
    glFinish();
    std::vector<uint8_t> pixels(4 * kW * kH);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
  }

  // Draws the frame with and without the cache (the cache sees only the first): the same pixels.
  void expect_frame(int value, const glm::vec3& background, const glm::vec3& live_colour, int copied, int drawn) {
    build(value);
    const std::vector<uint8_t> with = render(true, background, live_colour);
    const ImGuiWindowCache::Stats stats = renderer_->cache_stats();
    const std::vector<uint8_t> without = render(false, background, live_colour);
    int differ = 0;
    for (std::size_t i = 0; i < with.size(); ++i) differ += with[i] != without[i] ? 1 : 0;
    EXPECT_EQ(differ, 0) << "value " << value;
    EXPECT_EQ(stats.copied, copied) << "value " << value;
    EXPECT_EQ(stats.drawn, drawn) << "value " << value;
  }

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<ImGuiRenderer> renderer_;
  // Over the right part of the first window and most of the second (GL pixels, y up).
  PixelBox live_{150, 100, 290, 235};
};

TEST_F(WindowCacheTest, CopiesUnchangedWindowsAndDrawsTheSamePixels) {
  const glm::vec3 bg(0.07f, 0.07f, 0.08f);
  expect_frame(1, bg, glm::vec3(0.8f, 0.1f, 0.1f), 0, 2);  // nothing held yet
  // The same windows: both copied, the live box's new colour shows through where it should.
  expect_frame(1, bg, glm::vec3(0.1f, 0.7f, 0.2f), 2, 0);
  expect_frame(1, bg, glm::vec3(0.2f, 0.3f, 0.9f), 2, 0);
  // The first window's text changes: it is drawn, the second still copied.
  expect_frame(2, bg, glm::vec3(0.9f, 0.9f, 0.1f), 1, 1);
  expect_frame(2, bg, glm::vec3(0.5f, 0.1f, 0.6f), 2, 0);
  // Another colour beneath the windows: nothing held is valid.
  expect_frame(2, glm::vec3(0.3f, 0.3f, 0.3f), glm::vec3(0.5f, 0.1f, 0.6f), 0, 2);
}

TEST_F(WindowCacheTest, DoesNotCopyWhenTheFramebufferSizeChanges) {
  const glm::vec3 bg(0.07f, 0.07f, 0.08f);
  expect_frame(1, bg, glm::vec3(0.8f, 0.1f, 0.1f), 0, 2);
  expect_frame(1, bg, glm::vec3(0.8f, 0.1f, 0.1f), 2, 0);
  // A frame of another display size (the windows stay where they were): drawn, not copied.
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplOpenGL3_NewFrame();
  io.DisplaySize = ImVec2(kW - 20, kH);
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ImGui::Render();
  WindowCacheFrame frame;
  frame.background = bg;
  renderer_->draw(ImGui::GetDrawData(), &frame);
  expect_frame(1, bg, glm::vec3(0.8f, 0.1f, 0.1f), 0, 2);
}

}  // namespace
}  // namespace hcut::view
