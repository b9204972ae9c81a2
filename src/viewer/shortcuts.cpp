#include "viewer/shortcuts.h"

#include <array>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hcut::view {
namespace {
constexpr int kModMask = GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;

constexpr std::array<Shortcut, 20> kShortcuts{{
    {GLFW_KEY_F, 0, Action::FitModel, "F", "fit model"},
    {GLFW_KEY_R, 0, Action::ResetCamera, "R", "reset camera"},
    {GLFW_KEY_O, 0, Action::ToggleOrthographic, "O", "perspective / orthographic"},
    {GLFW_KEY_W, 0, Action::ToggleWireframe, "W", "wireframe"},
    {GLFW_KEY_I, 0, Action::ToggleIsolines, "I", "isolines (plain and distance colour)"},
    {GLFW_KEY_C, 0, Action::CycleColour, "C", "cycle colour: plain, distance, checkerboard, stretch"},
    {GLFW_KEY_M, 0, Action::CycleMethod, "M", "cycle method: field, left slot, right slot"},
    {GLFW_KEY_1, 0, Action::LayoutSingle, "1", "single view"},
    {GLFW_KEY_2, 0, Action::LayoutSideBySide, "2", "side by side: 3D | 3D"},
    {GLFW_KEY_3, 0, Action::LayoutUV, "3", "UV layout of one method"},
    {GLFW_KEY_4, 0, Action::LayoutUVPair, "4", "both UV maps: UV | UV"},
    {GLFW_KEY_5, 0, Action::LayoutGrid, "5", "2x2: each method's surface above its UV map"},
    {GLFW_KEY_L, 0, Action::ToggleLinkedCameras, "L", "link / unlink the side-by-side cameras"},
    {GLFW_KEY_S, 0, Action::SaveScreenshot, "S", "save screenshot"},
    {GLFW_KEY_O, GLFW_MOD_CONTROL, Action::OpenBrowser, "Ctrl+O", "open a model (or drop a file on the window)"},
    {GLFW_KEY_P, 0, Action::TogglePanel, "P", "show / hide the sidebar"},
    {GLFW_KEY_TAB, 0, Action::ToggleSidebar, "Tab", "collapse / expand the sidebar"},
    {GLFW_KEY_ESCAPE, 0, Action::CancelJob, "Esc", "cancel the running job; close the file browser"},
    {GLFW_KEY_H, 0, Action::ToggleHelp, "H", "this help"},
    {GLFW_KEY_F1, 0, Action::ToggleHelp, "F1", "this help"},
}};
}  // namespace

std::span<const Shortcut> shortcuts() { return kShortcuts; }

std::optional<Action> action_for_key(int key, int mods) {
  mods &= kModMask;
  for (const Shortcut& s : kShortcuts)
    if (s.key == key && s.mods == mods) return s.action;
  return std::nullopt;
}

void KeyQueue::on_key(int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_PRESS) presses_.push_back({key, mods});
}

std::vector<Action> KeyQueue::take(bool keyboard_taken) {
  std::vector<Action> out;
  if (!keyboard_taken)
    for (const Press& p : presses_)
      if (auto a = action_for_key(p.key, p.mods)) out.push_back(*a);
  presses_.clear();
  return out;
}

}  // namespace hcut::view
