#include "viewer/file_browser.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace hcut::view {
namespace fs = std::filesystem;
namespace {
bool is_mesh_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}
}  // namespace

FileBrowser::FileBrowser() {
  std::error_code ec;
  dir_ = fs::current_path(ec);
  refresh();
}

void FileBrowser::set_directory(const fs::path& dir) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(dir, ec);
  dir_ = ec ? dir : canonical;
  refresh();
}

void FileBrowser::refresh() {
  entries_.clear();
  error_.clear();
  selected_ = -1;
  path_input_ = dir_.string();
  std::error_code ec;
  for (fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    const fs::directory_entry& e = *it;
    std::error_code e2;
    const bool is_dir = e.is_directory(e2);
    if (!is_dir && !all_files_ && !is_mesh_file(e.path())) continue;
    entries_.push_back({e.path().filename().string(), is_dir, is_dir ? 0 : e.file_size(e2)});
  }
  if (ec) error_ = dir_.string() + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return a.is_dir != b.is_dir ? a.is_dir : a.name < b.name;
  });
}

std::optional<std::string> FileBrowser::draw(bool* open) {
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(520, 420), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Open model", open)) {
    ImGui::End();
    return chosen;
  }
  if (ImGui::Button("Up")) set_directory(dir_.parent_path());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##dir", &path_input_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::error_code ec;
    if (fs::is_directory(path_input_, ec)) set_directory(path_input_);
    else if (fs::is_regular_file(path_input_, ec)) chosen = path_input_;
  }
  if (ImGui::Checkbox("all files", &all_files_)) refresh();
  ImGui::SameLine();
  ImGui::TextDisabled("(.off .obj .ply .stl)");
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  std::optional<fs::path> enter;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const Entry& e = entries_[i];
    char label[600];
    if (e.is_dir) std::snprintf(label, sizeof label, "[dir] %s", e.name.c_str());
    else std::snprintf(label, sizeof label, "%s  (%.1f KB)", e.name.c_str(), double(e.size) / 1024.0);
    if (ImGui::Selectable(label, selected_ == i, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (e.is_dir) enter = dir_ / e.name;
        else chosen = (dir_ / e.name).string();
      }
    }
  }
  ImGui::EndChild();
  const bool can_open = selected_ >= 0 && selected_ < static_cast<int>(entries_.size());
  if (ImGui::Button("Open") && can_open) {
    const Entry& e = entries_[selected_];
    if (e.is_dir) enter = dir_ / e.name;
    else chosen = (dir_ / e.name).string();
  }
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) refresh();
  ImGui::End();
  if (enter) set_directory(*enter);
  if (chosen && open) *open = false;
  return chosen;
}

RecentFiles::RecentFiles() {
  const char* home = std::getenv("HOME");
  if (!home || !*home) return;
  store_ = fs::path(home) / ".config" / "hcut" / "recent-files";
  std::ifstream in(store_);
  std::string line;
  while (std::getline(in, line) && paths_.size() < 10)
    if (!line.empty()) paths_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  const std::string p = ec ? path : abs.lexically_normal().string();
  paths_.erase(std::remove(paths_.begin(), paths_.end(), p), paths_.end());
  paths_.insert(paths_.begin(), p);
  if (paths_.size() > 10) paths_.resize(10);
  if (store_.empty()) return;
  fs::create_directories(store_.parent_path(), ec);
  std::ofstream out(store_);
  for (const auto& s : paths_) out << s << "\n";
}

}  // namespace hcut::view
