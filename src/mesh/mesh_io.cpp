#include "mesh/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mesh/atomic_file.h"
#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"

namespace hcut {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext.empty() ? ext : ext.substr(1);
}

// Guesses the format from the content, for files without a known extension; "" when unknown.
std::string sniff_format(const std::string& content) {
  size_t pos = 0;
  // Skip comment lines (OFF allows them before the header) and blank space.
  while (pos < content.size()) {
    pos = content.find_first_not_of(" \t\r\n", pos);
    if (pos == std::string::npos) return "";
    if (content[pos] != '#') break;
    pos = content.find('\n', pos);
    if (pos == std::string::npos) return "";
  }
  const std::string word = content.substr(pos, content.find_first_of(" \t\r\n", pos) - pos);
  if (word == "ply") return "ply";
  if (word.size() >= 3 && word.size() <= 6 && word.substr(word.size() - 3) == "OFF") return "off";
  if (word == "solid") return "stl";
  if (word == "v" || word == "vn" || word == "vt" || word == "o" || word == "g" || word == "mtllib") return "obj";
  if (content.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, content.data() + 80, 4);
    if (content.size() == 84 + 50ull * n) return "stl";
  }
  return "";
}

}  // namespace

Mesh load_mesh(const std::string& path, LoadReport* report) {
  LoadReport local;
  LoadReport& rep = report ? *report : local;
  rep = LoadReport();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (" + std::strerror(errno) + ")");
  std::string content;
  {
    // In blocks rather than by character (also for files whose size is not known in advance).
    constexpr std::streamsize kBlock = 1 << 20;
    std::streamsize got = 0;
    if (const auto size = std::filesystem::file_size(path, ec); !ec) content.reserve(size + kBlock);
    do {
      const size_t have = content.size();
      content.resize(have + kBlock);
      in.read(content.data() + have, kBlock);
      got = in.gcount();
      content.resize(have + static_cast<size_t>(got));
    } while (got == kBlock && in);
  }
  if (in.bad()) throw InputError(path + ": cannot read the file");
  if (content.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": the file is empty");

  std::string format = lower_extension(path);
  if (format != "off" && format != "obj" && format != "ply" && format != "stl") {
    const std::string guess = sniff_format(content);
    if (guess.empty())
      throw InputError(path + ": unknown mesh format (extension '" + lower_extension(path) +
                       "'; supported: .off .obj .ply .stl) and the content is none of them");
    rep.warnings.push_back("unknown extension '" + lower_extension(path) + "': reading it as " + guess +
                           " by its content");
    format = guess;  // the readers take the content (OBJ reads by name), whatever the extension
  }
  rep.format = format;
  PolygonSoup soup;
  if (format == "off")
    soup = detail::read_off(path, content, rep);
  else if (format == "obj")
    soup = detail::read_obj(path, rep);
  else if (format == "ply")
    soup = detail::read_ply(path, content, rep);
  else
    soup = detail::read_stl(path, content, rep);
  content.clear();
  content.shrink_to_fit();
  return mesh_from_soup(soup, path, &rep);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.write(text.data(), text.size());
  file.commit();
}

namespace {

void append_point(std::string& out, const char* prefix, const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%.17g %.17g %.17g\n", prefix, p[0], p[1], p[2]);
  out += buf;
}

}  // namespace

void save_obj(const std::string& path, const Mesh& mesh, const ObjUV* uv) {
  if (uv) {
    if (uv->face_uv.size() != mesh.n_faces())
      throw std::invalid_argument("save_obj: face_uv has " + std::to_string(uv->face_uv.size()) + " entries for " +
                                  std::to_string(mesh.n_faces()) + " faces");
    for (const auto& f : uv->face_uv)
      for (int k : f)
        if (k < 0 || k >= static_cast<int>(uv->uv.size()))
          throw std::invalid_argument("save_obj: UV index " + std::to_string(k) + " out of range");
  }
  std::string out;
  out.reserve(mesh.n_vertices() * 60 + mesh.n_faces() * 30);
  out += "# written by hcut\n";
  for (auto v : mesh.vertices()) append_point(out, "v ", mesh.point(v));
  if (uv) {
    char buf[64];
    for (const auto& t : uv->uv) {
      std::snprintf(buf, sizeof buf, "vt %.17g %.17g\n", t[0], t[1]);
      out += buf;
    }
  }
  for (auto f : mesh.faces()) {
    out += 'f';
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      out += ' ';
      out += std::to_string(v.idx() + 1);
      if (uv) {
        out += '/';
        out += std::to_string(uv->face_uv[f.idx()][k] + 1);
      }
      ++k;
    }
    out += '\n';
  }
  write_file_atomically(path, out);
}

void save_off(const std::string& path, const Mesh& mesh) {
  std::string out;
  out.reserve(mesh.n_vertices() * 60 + mesh.n_faces() * 30);
  out += "OFF\n" + std::to_string(mesh.n_vertices()) + " " + std::to_string(mesh.n_faces()) + " " +
         std::to_string(mesh.n_edges()) + "\n";
  for (auto v : mesh.vertices()) append_point(out, "", mesh.point(v));
  for (auto f : mesh.faces()) {
    out += '3';
    for (auto v : mesh.fv_range(f)) out += ' ' + std::to_string(v.idx());
    out += '\n';
  }
  write_file_atomically(path, out);
}

}  // namespace hcut
