// FileBrowser's window: an opaque modal popup (the panel under it neither shows through nor takes
// clicks), with the path field, the listing and the error of the last typed path.
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "viewer/file_browser.h"

namespace hcut::view {
namespace fs = std::filesystem;

namespace {
constexpr const char* kTitle = "Open model";
}  // namespace

std::optional<std::string> FileBrowser::draw(bool* open) {
  std::optional<std::string> chosen;
  if (!*open) return chosen;
  if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(560.0f, 0.9f * display.x), std::min(440.0f, 0.85f * display.y)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 0.5f * display.y), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(1.0f);
  if (!ImGui::BeginPopupModal(kTitle, open)) return chosen;
  if (ImGui::Button("Up")) set_directory(dir_.parent_path());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##dir", &path_input_, ImGuiInputTextFlags_EnterReturnsTrue)) chosen = enter_path(path_input_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("type a folder or a file and press Enter");
  if (ImGui::Checkbox("all files", &all_files_)) refresh();
  ImGui::SameLine();
  ImGui::TextDisabled("(.off .obj .ply .stl)");
  if (!error_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  std::optional<fs::path> enter;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const Entry& e = entries_[i];
    char label[600];
    if (e.is_dir)
      std::snprintf(label, sizeof label, "[dir] %s", e.name.c_str());
    else
      std::snprintf(label, sizeof label, "%s  (%.1f KB)", e.name.c_str(), double(e.size) / 1024.0);
    if (ImGui::Selectable(label, selected_ == i, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (e.is_dir)
          enter = dir_ / e.name;
        else
          chosen = (dir_ / e.name).string();
      }
    }
  }
  if (entries_.empty() && error_.empty()) ImGui::TextDisabled("no model files here (tick 'all files' to see all)");
  ImGui::EndChild();
  const bool can_open = selected_ >= 0 && selected_ < static_cast<int>(entries_.size());
  ImGui::BeginDisabled(!can_open);
  if (ImGui::Button("Open")) {
    const Entry& e = entries_[selected_];
    if (e.is_dir)
      enter = dir_ / e.name;
    else
      chosen = (dir_ / e.name).string();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) refresh();
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) *open = false;
  if (enter) set_directory(*enter);
  if (chosen) *open = false;
  if (!*open) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

}  // namespace hcut::view
