// Keyboard shortcuts: one action per key and modifier set, and presses queued from GLFW's callback.
#include <gtest/gtest.h>

#include <set>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/shortcuts.h"

using namespace hcut::view;

TEST(Shortcuts, CtrlOOpensTheBrowserOnly) {
  EXPECT_EQ(action_for_key(GLFW_KEY_O, GLFW_MOD_CONTROL), Action::OpenBrowser);
  EXPECT_EQ(action_for_key(GLFW_KEY_O, 0), Action::ToggleOrthographic);
  // Through the queue, as the viewer sees it: one action, not the browser and the projection.
  KeyQueue q;
  q.on_key(GLFW_KEY_LEFT_CONTROL, 0, GLFW_PRESS, GLFW_MOD_CONTROL);
  q.on_key(GLFW_KEY_O, 0, GLFW_PRESS, GLFW_MOD_CONTROL);
  const std::vector<Action> a = q.take(false);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], Action::OpenBrowser);
}

TEST(Shortcuts, ModifiersMustMatchExceptLocks) {
  EXPECT_FALSE(action_for_key(GLFW_KEY_O, GLFW_MOD_SHIFT));
  EXPECT_FALSE(action_for_key(GLFW_KEY_W, GLFW_MOD_CONTROL));  // Ctrl+W is not "wireframe"
  EXPECT_FALSE(action_for_key(GLFW_KEY_S, GLFW_MOD_ALT));
  EXPECT_EQ(action_for_key(GLFW_KEY_W, GLFW_MOD_CAPS_LOCK), Action::ToggleWireframe);
  EXPECT_EQ(action_for_key(GLFW_KEY_O, GLFW_MOD_CONTROL | GLFW_MOD_NUM_LOCK), Action::OpenBrowser);
}

TEST(Shortcuts, NoKeyHasTwoActions) {
  std::set<std::pair<int, int>> seen;
  for (const Shortcut& s : shortcuts()) EXPECT_TRUE(seen.insert({s.key, s.mods}).second) << s.keys;
}

TEST(Shortcuts, EveryActionHasAKeyAndAHelpLine) {
  std::set<Action> bound;
  for (const Shortcut& s : shortcuts()) {
    bound.insert(s.action);
    EXPECT_NE(std::string(s.keys), "");
    EXPECT_NE(std::string(s.what), "");
  }
  EXPECT_EQ(bound.size(), static_cast<std::size_t>(Action::ToggleHelp) + 1);
}

// A tap shorter than a frame: press and release both arrive before the frame reads the keys. A
// per-frame look at the key's state sees it up; the queue still has the press.
TEST(KeyQueue, ATapWithinOneFrameCounts) {
  KeyQueue q;
  q.on_key(GLFW_KEY_W, 25, GLFW_PRESS, 0);
  q.on_key(GLFW_KEY_W, 25, GLFW_RELEASE, 0);
  const std::vector<Action> a = q.take(false);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], Action::ToggleWireframe);
  EXPECT_TRUE(q.take(false).empty());  // drained
}

TEST(KeyQueue, TwoTapsInOneFrameAreTwoActions) {
  KeyQueue q;
  for (int i = 0; i < 2; ++i) {
    q.on_key(GLFW_KEY_I, 31, GLFW_PRESS, 0);
    q.on_key(GLFW_KEY_I, 31, GLFW_RELEASE, 0);
  }
  EXPECT_EQ(q.take(false).size(), 2u);  // isolines toggled twice: back where they were
}

TEST(KeyQueue, RepeatsAndReleasesAreNotPresses) {
  KeyQueue q;
  q.on_key(GLFW_KEY_C, 54, GLFW_PRESS, 0);
  q.on_key(GLFW_KEY_C, 54, GLFW_REPEAT, 0);
  q.on_key(GLFW_KEY_C, 54, GLFW_REPEAT, 0);
  q.on_key(GLFW_KEY_C, 54, GLFW_RELEASE, 0);
  EXPECT_EQ(q.take(false).size(), 1u);
}

TEST(KeyQueue, TypingInATextFieldTriggersNothing) {
  KeyQueue q;
  q.on_key(GLFW_KEY_S, 39, GLFW_PRESS, 0);
  EXPECT_TRUE(q.take(true).empty());
  EXPECT_TRUE(q.take(false).empty());  // dropped, not delayed
}
