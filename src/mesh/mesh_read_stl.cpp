// STL through OpenMesh's reader. OpenMesh's own importer builds a mesh and silently drops faces it
// cannot add, so we give the reader an importer that only collects the raw soup; we also check the
// size / facet keywords ourselves to compare what the file declares with what was read.
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"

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
