// The in-app file browser (Dear ImGui + std::filesystem; no other GUI toolkit) and the list of
// recently opened files (kept in $HOME/.config/hcut/recent-files, one path a line).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hcut::view {

class FileBrowser {
 public:
  FileBrowser();
  // Draws the browser window while *open; returns a file the user chose (double click or Open).
  std::optional<std::string> draw(bool* open);
  void set_directory(const std::filesystem::path& dir);

 private:
  void refresh();
  std::filesystem::path dir_;
  struct Entry {
    std::string name;
    bool is_dir;
    std::uintmax_t size;
  };
  std::vector<Entry> entries_;
  std::string error_;
  std::string path_input_;
  int selected_ = -1;
  bool all_files_ = false;
};

class RecentFiles {
 public:
  RecentFiles();  // loads the list (missing file: empty list)
  void add(const std::string& path);  // moves it to the front and saves (failures are ignored)
  const std::vector<std::string>& list() const { return paths_; }

 private:
  std::filesystem::path store_;
  std::vector<std::string> paths_;
};

}  // namespace hcut::view
