#include "viewer/file_browser.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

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
  for (fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const fs::directory_entry& e = *it;
    std::error_code e2;
    const bool is_dir = e.is_directory(e2);
    if (!is_dir && !all_files_ && !is_mesh_file(e.path())) continue;
    entries_.push_back({e.path().filename().string(), is_dir, is_dir ? 0 : e.file_size(e2)});
  }
  if (ec) error_ = dir_.string() + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.is_dir != b.is_dir ? a.is_dir : a.name < b.name; });
}

std::optional<std::string> FileBrowser::enter_path(const std::string& typed) {
  std::error_code ec;
  const fs::file_status st = fs::status(typed, ec);
  if (fs::is_directory(st)) {
    set_directory(typed);
    return std::nullopt;
  }
  if (fs::is_regular_file(st)) return typed;
  error_ = typed.empty()    ? std::string("type a folder or a file path")
           : fs::exists(st) ? typed + ": not a file or folder"
                            : typed + ": no such file or folder";
  return std::nullopt;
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
