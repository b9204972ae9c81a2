// The viewer's keyboard shortcuts: one table that both the key handling and the Help page read, and
// the queue of key presses filled by GLFW's key callback (so a tap shorter than a frame still counts:
// polling key state once per frame misses a press released before the frame starts).
// GL-free; key codes and modifier bits are GLFW's.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace hcut::view {

enum class Action {
  FitModel,
  ResetCamera,
  ToggleOrthographic,
  ToggleWireframe,
  ToggleIsolines,
  ToggleLinkedCameras,
  LayoutSingle,
  LayoutSideBySide,
  LayoutUV,
  LayoutUVPair,
  LayoutGrid,
  ToggleSidebar,
  CycleMethod,
  CycleColour,
  TogglePanel,
  SaveScreenshot,
  OpenBrowser,
  CancelJob,
  ToggleHelp,
};

struct Shortcut {
  int key;   // GLFW_KEY_*
  int mods;  // exact GLFW_MOD_* bits that must be held (Shift, Ctrl, Alt, Super; not Caps/Num Lock)
  Action action;
  const char* keys;  // as the Help page shows it
  const char* what;
};

std::span<const Shortcut> shortcuts();

// The action of a key pressed with these modifiers, if any: "O" toggles orthographic, "Ctrl+O"
// opens the browser and nothing else. Lock modifiers are ignored.
std::optional<Action> action_for_key(int key, int mods);

// Key presses in arrival order, filled from GLFW's key callback (main thread, inside glfwPollEvents)
// and drained once per frame.
class KeyQueue {
 public:
  // The arguments of GLFWkeyfun. Presses are kept; repeats and releases are not.
  void on_key(int key, int scancode, int action, int mods);
  // The actions of the presses since the last call; when `keyboard_taken` (a text field has the
  // keyboard) the presses are dropped instead.
  std::vector<Action> take(bool keyboard_taken);

 private:
  struct Press {
    int key, mods;
  };
  std::vector<Press> presses_;
};

}  // namespace hcut::view
