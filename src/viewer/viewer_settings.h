// Settings hcut-view remembers between interactive runs (headless runs neither read nor write
// them, so screenshots depend on the command line alone): what the panel edits that is a
// preference (layout, colours, lines, palette, sidebar), and the last camera with the model it was
// on. An imgui.ini-like text file of "key=value" lines in $XDG_CONFIG_HOME/hcut (else
// ~/.config/hcut)/hcut-view.ini; unknown keys and bad values are skipped. GL-free.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "viewer/camera.h"
#include "viewer/ui_state.h"

namespace hcut::view {

struct RememberedCamera {
  std::string model;  // absolute path of the model it was on
  CameraState state;
};

std::string settings_to_text(const UiState& ui, const std::optional<RememberedCamera>& camera);
// Applies what the text holds to ui; returns the camera when it has one.
std::optional<RememberedCamera> settings_from_text(const std::string& text, UiState& ui);

// The settings file ("" when there is no home or config directory).
std::filesystem::path settings_path();

}  // namespace hcut::view
