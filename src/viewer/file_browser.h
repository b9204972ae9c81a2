// The in-app file browser (Dear ImGui + std::filesystem; no other GUI toolkit) and the list of
// recently opened files (kept in $HOME/.config/hcut/recent-files, one path a line). The browser is
// an opaque modal window; what it does with a typed path or a chosen entry is GL-free
// (file_browser.cpp, unit-tested), its drawing is in file_browser_draw.cpp.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hcut::view {

class FileBrowser {
 public:
  FileBrowser();
  struct Entry {
    std::string name;
    bool is_dir;
    std::uintmax_t size;
  };

  // Draws the browser as a modal window while *open; returns a file the user chose (double click,
  // Open, or a file's path typed and entered).
  std::optional<std::string> draw(bool* open);
  void set_directory(const std::filesystem::path& dir);
  // A path typed into the path field and entered: a folder is listed, a file is returned; anything
  // else sets error() ("<path>: no such file or folder") and keeps the listing and the typed text.
  std::optional<std::string> enter_path(const std::string& typed);

  const std::filesystem::path& directory() const { return dir_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& error() const { return error_; }

 private:
  void refresh();
  std::filesystem::path dir_;
  std::vector<Entry> entries_;
  std::string error_;
  std::string path_input_;
  int selected_ = -1;
  bool all_files_ = false;
};

class RecentFiles {
 public:
  RecentFiles();                      // loads the list (missing file: empty list)
  void add(const std::string& path);  // moves it to the front and saves (failures are ignored)
  const std::vector<std::string>& list() const { return paths_; }

 private:
  std::filesystem::path store_;
  std::vector<std::string> paths_;
};

}  // namespace hcut::view
