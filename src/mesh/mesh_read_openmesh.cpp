// PLY and STL through OpenMesh's readers. OpenMesh's own importer builds a mesh and silently drops
// faces it cannot add, so we give the readers an importer that only collects the raw soup; we also
// parse the header / size ourselves to compare what the file declares with what was read.
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"
#include "mesh/detail/ply_coordinates.h"

namespace hcut::detail {
namespace {

using namespace OpenMesh;

class SoupImporter : public IO::BaseImporter {
 public:
  PolygonSoup soup;

  VertexHandle add_vertex(const Vec3f& p) override { return add_vertex(Vec3d(p[0], p[1], p[2])); }
  VertexHandle add_vertex(const Vec3d& p) override {
    soup.points.emplace_back(p[0], p[1], p[2]);
    return VertexHandle(static_cast<int>(soup.points.size()) - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(const VHandles& ids) override {
    std::vector<int> face(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) face[k] = ids[k].idx();
    soup.faces.push_back(std::move(face));
    return FaceHandle(static_cast<int>(soup.faces.size()) - 1);
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void set_point(VertexHandle v, const Vec3f& p) override {
    if (v.idx() >= 0 && v.idx() < static_cast<int>(soup.points.size()))
      soup.points[v.idx()] = hcut::Vec3(p[0], p[1], p[2]);
  }
  // Everything else a reader may hand over (normals, colours, texture coordinates, status) is unused.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
  size_t n_vertices() const override { return soup.points.size(); }
  size_t n_faces() const override { return soup.faces.size(); }
  size_t n_edges() const override { return 0; }
};

// Runs one OpenMesh reader on the file with its console output silenced (we report errors ourselves).
PolygonSoup read_with_openmesh(const std::string& path, const std::string& ext, bool binary,
                               const std::string& declared) {
  SoupImporter importer;
  IO::Options options;
  if (binary) options += IO::Options::Binary;
  const bool err_on = omerr().is_enabled(), log_on = omlog().is_enabled(), out_on = omout().is_enabled();
  omerr().disable(), omlog().disable(), omout().disable();
  std::ifstream in(path, std::ios::binary);
  const bool ok = in && IO::IOManager().read(in, ext, importer, options);
  if (err_on) omerr().enable();
  if (log_on) omlog().enable();
  if (out_on) omout().enable();
  if (!ok)
    throw InputError(path + ": truncated or malformed file: " + declared + ", but OpenMesh's " + ext +
                     " reader stopped early");
  return std::move(importer.soup);
}

std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

PolygonSoup read_ply(const std::string& path, const std::string& content, LoadReport& report) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  if (content.compare(0, 3, "ply") != 0 || (content.size() > 3 && content[3] != '\n' && content[3] != '\r'))
    fail("not a PLY file (it does not start with 'ply')");
  // 'end_header' must be a line of its own: OpenMesh's reader loops forever when it is glued to
  // another line ("...vertex_indices*float32end_header", found by fuzz_load_ply_ascii).
  size_t end = content.find("\nend_header");
  while (end != std::string::npos && end + 11 < content.size() && content[end + 11] != '\n' &&
         content[end + 11] != '\r')
    end = content.find("\nend_header", end + 1);
  if (end == std::string::npos) fail("truncated PLY header (no 'end_header' line)");
  ++end;
  // Our own strict header check: OpenMesh's reader can loop forever on a malformed header.
  std::istringstream header(content.substr(0, end));
  std::string line, format;
  long long nv = -1, nf = -1;
  int line_number = 0;
  struct Element {
    std::string name;
    long long count = 0;
    int properties = 0;
    bool first_is_list = false;
  };
  std::vector<Element> elements;   // in header order
  std::vector<PlyElement> layout;  // the same, with every property (for reread_ply_coordinates)
  bool in_vertex = false;
  int xyz = 0;
  static const std::set<std::string> kTypes = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                               "float", "double", "int8",    "uint8",  "int16", "uint16",
                                               "int32", "uint32", "float32", "float64"};
  while (std::getline(header, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string w;
    if (!(words >> w)) continue;
    const std::string where = "PLY header line " + std::to_string(line_number) + " ('" + line.substr(0, 60) + "')";
    if (line_number == 1 || w == "comment" || w == "obj_info") continue;
    if (w == "format") {
      // The version must be a number: "=.0" made OpenMesh's header parser loop forever
      // (found by fuzz_load_ply_binary). And it must be 1.0, the only PLY version: OpenMesh hung
      // in its own error output on "1333...3.0" (also found by fuzz_load_ply_binary).
      std::string version, rest;
      words >> format >> version;
      char* stop = nullptr;
      const double v = std::strtod(version.c_str(), &stop);
      if (version.empty() || stop != version.c_str() + version.size() || (words >> rest)) fail("malformed " + where);
      if (v != 1.0) fail("unsupported PLY version '" + version.substr(0, 20) + "' (only 1.0 exists) in " + where);
    } else if (w == "element") {
      std::string what, count, rest;
      if (!(words >> what >> count) || (words >> rest)) fail("malformed " + where);
      errno = 0;
      char* stop = nullptr;
      const long long n = std::strtoll(count.c_str(), &stop, 10);
      // stop must reach the token's end: a count with an embedded NUL ("\0\0018") once passed as 0.
      if (stop != count.c_str() + count.size() || count.empty() || n < 0 || n > 2000000000LL || errno == ERANGE)
        fail("bad element count in " + where);
      elements.push_back({what, n});
      layout.push_back({what, n, {}});
      in_vertex = what == "vertex";
      if (what == "vertex") nv = n;
      if (what == "face") nf = n;
    } else if (w == "property") {
      std::string type, a, b, rest;
      if (!(words >> type)) fail("malformed " + where);
      if (elements.empty()) fail("property before any element in " + where);
      if (elements.back().properties++ == 0) elements.back().first_is_list = type == "list";
      {
        std::istringstream rest_of_line(line);
        std::string skip, t1, t2, t3, t4;
        rest_of_line >> skip >> t1 >> t2 >> t3 >> t4;  // property TYPE NAME | property list N ITEM NAME
        layout.back().properties.push_back(type == "list" ? PlyProperty{t3, t4, true} : PlyProperty{t1, t2, false});
      }
      if (type == "list") {
        if (!(words >> a >> b >> rest) || !kTypes.count(a) || !kTypes.count(b) || a.find("float") == 0 || a == "double")
          fail("malformed " + where);
        // A 32-bit list count in a binary body makes OpenMesh read up to billions of items past the
        // end of the file (a hang, found by fuzz_load_ply_binary): 8- and 16-bit counts only.
        if (format != "ascii" && a != "uchar" && a != "uint8" && a != "char" && a != "int8" && a != "ushort" &&
            a != "uint16" && a != "short" && a != "int16")
          fail("binary PLY list count type '" + a + "' is not supported (use uchar or ushort) in " + where);
      } else {
        if (!kTypes.count(type) || !(words >> a)) fail("malformed " + where);
        if (in_vertex && (a == "x" || a == "y" || a == "z")) ++xyz;
      }
    } else {
      fail("malformed " + where);
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    fail("unknown PLY format '" + format + "'");
  if (nv < 0) fail("the PLY header declares no vertex element");
  if (xyz != 3) fail("the PLY vertex element lacks x, y, z properties");
  if (nf < 0) fail("the PLY header declares no face element");
  if (format == "ascii") {
    // OpenMesh's ASCII reader can loop (practically) forever on bodies it misreads: we check them
    // first. One element per line, in header order.
    size_t pos = content.find('\n', end);
    pos = pos == std::string::npos ? content.size() : pos + 1;
    for (const Element& el : elements)
      for (long long i = 0; i < el.count; ++i) {
        if (pos >= content.size())
          fail("truncated PLY: the header declares " + std::to_string(el.count) + " " + el.name +
               " elements, but the file ends after " + std::to_string(i));
        size_t eol = content.find('\n', pos);
        if (eol == std::string::npos) eol = content.size();
        // The line must hold exactly what the header declares, each number whole and in its type's
        // range. OpenMesh reads tokens, not lines, with C++ streams: a split or merged line, a glued
        // "0-5" (read as 0 and -5), an int that overflows or "nan" (the stream fails) shifted or
        // stalled its reading, and it then hung (all found by fuzz_load_ply_ascii).
        std::istringstream words(content.substr(pos, eol - pos));
        std::vector<std::string> toks;
        for (std::string tok; words >> tok;) toks.push_back(tok);
        auto what = [&] { return el.name + " " + std::to_string(i); };  // only for messages
        std::size_t k = 0;
        auto number = [&](const std::string& type, const char* label = nullptr) -> double {
          if (k >= toks.size())
            fail("malformed PLY: " + what() + " has " + std::to_string(toks.size()) +
                 " numbers on its line, fewer "
                 "than the header declares");
          const std::string& tok = toks[k++];
          auto bad = [&] { return "malformed PLY: " + what() + " has '" + tok.substr(0, 20) + "', which is not "; };
          if (tok.find_first_not_of("0123456789+-.eE") != std::string::npos) fail(bad() + "a number");
          char* stop = nullptr;
          errno = 0;
          if (type.find("float") == 0 || type == "double") {
            const double v = std::strtod(tok.c_str(), &stop);
            if (stop != tok.c_str() + tok.size() || !std::isfinite(v) || (errno == ERANGE && v != 0))
              fail(bad() + "a finite " + type);
            return v;
          }
          const long long v = std::strtoll(tok.c_str(), &stop, 10);
          long long lo = 0, hi = 0;
          if (type == "char" || type == "int8")
            lo = -128, hi = 127;
          else if (type == "uchar" || type == "uint8")
            lo = 0, hi = 255;
          else if (type == "short" || type == "int16")
            lo = -32768, hi = 32767;
          else if (type == "ushort" || type == "uint16")
            lo = 0, hi = 65535;
          else if (type == "int" || type == "int32")
            lo = -2147483648LL, hi = 2147483647LL;
          else
            lo = 0, hi = 4294967295LL;  // uint, uint32
          if (stop != tok.c_str() + tok.size() || errno == ERANGE || v < lo || v > hi)
            fail(bad() + (label ? label : ("a " + type).c_str()));
          return static_cast<double>(v);
        };
        for (const PlyProperty& p : layout[&el - elements.data()].properties) {
          if (!p.list) {
            number(p.type);
            continue;
          }
          // The count: a small non-negative integer (a negative or fractional one made OpenMesh
          // read for billions of items).
          const double n = number("ushort", "a valid list count");
          if (n > static_cast<double>(toks.size() - k))
            fail("malformed PLY: " + what() + " has the list count '" + toks[k - 1].substr(0, 20) + "' followed by " +
                 std::to_string(toks.size() - k) + " numbers");
          for (int j = 0; j < static_cast<int>(n); ++j) number(p.type);
        }
        if (k != toks.size())
          fail("malformed PLY: " + what() + " has " + std::to_string(toks.size()) +
               " numbers on its line, the "
               "header declares " +
               std::to_string(k));
        pos = eol + 1;
      }
  }
  report.declared_vertices = static_cast<int>(nv);
  report.declared_faces = static_cast<int>(nf);
  PolygonSoup soup = read_with_openmesh(
      path, "ply", format != "ascii",
      "the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces");
  if (static_cast<long long>(soup.points.size()) != nv || static_cast<long long>(soup.faces.size()) != nf)
    fail("truncated or malformed PLY: the header declares " + std::to_string(nv) + " vertices and " +
         std::to_string(nf) + " faces, but " + std::to_string(soup.points.size()) + " vertices and " +
         std::to_string(soup.faces.size()) + " faces were read");
  // OpenMesh hands double coordinates over as floats: read them again in full precision.
  bool doubles = false;
  for (const PlyElement& el : layout)
    if (el.name == "vertex")
      for (const PlyProperty& p : el.properties)
        if (!p.list && (p.name == "x" || p.name == "y" || p.name == "z") && (p.type == "double" || p.type == "float64"))
          doubles = true;
  if (doubles) {
    const std::size_t eol = content.find('\n', end);
    const std::size_t body = eol == std::string::npos ? content.size() : eol + 1;
    if (!reread_ply_coordinates(path, content, body, format, layout, soup.points))
      report.warnings.push_back(
          "double-precision coordinates read in single precision (a list property in or "
          "before the vertex element hides their position)");
  }
  return soup;
}

PolygonSoup read_stl(const std::string& path, const std::string& content, LoadReport& report) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  // Binary: 80-byte header, uint32 count, 50 bytes per facet. Some binary files start with "solid"
  // too, so the size decides first.
  bool binary = false;
  long long declared = -1;
  if (content.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, content.data() + 80, 4);  // little endian on every platform we build for
    if (content.size() == 84 + 50ull * n) binary = true, declared = n;
  }
  if (!binary) {
    const size_t first = content.find_first_not_of(" \t\r\n");
    const bool ascii = first != std::string::npos && to_lower(content.substr(first, 5)) == "solid";
    if (!ascii) {
      if (content.size() >= 84) {
        uint32_t n = 0;
        std::memcpy(&n, content.data() + 80, 4);
        fail("truncated or malformed binary STL: the header declares " + std::to_string(n) + " facets (" +
             std::to_string(84 + 50ull * n) + " bytes), but the file has " + std::to_string(content.size()) + " bytes");
      }
      fail("not an STL file (too short for binary STL and no 'solid' keyword)");
    }
    const std::string lower = to_lower(content);
    if (lower.find("endsolid") == std::string::npos) fail("truncated ASCII STL (no 'endsolid')");
    declared = 0;
    for (size_t pos = lower.find("endfacet"); pos != std::string::npos; pos = lower.find("endfacet", pos + 8))
      ++declared;
    long long facets = 0;
    for (size_t pos = lower.find("facet"); pos != std::string::npos; pos = lower.find("facet", pos + 5))
      if (pos < 3 || lower.compare(pos - 3, 3, "end") != 0) ++facets;
    if (facets != declared)
      fail("malformed ASCII STL: " + std::to_string(facets) + " 'facet' but " + std::to_string(declared) +
           " 'endfacet'");
  }
  report.declared_faces = static_cast<int>(declared);
  PolygonSoup soup =
      read_with_openmesh(path, "stl", binary, "the file declares " + std::to_string(declared) + " facets");
  if (static_cast<long long>(soup.faces.size()) != declared)
    fail("the file declares " + std::to_string(declared) + " facets but " + std::to_string(soup.faces.size()) +
         " were read (facets with coincident corners are not supported)");
  return soup;
}

}  // namespace hcut::detail
