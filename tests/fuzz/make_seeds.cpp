// Writes the seed corpora of the fuzz targets from the project's own generators: shapes.h and
// genus_surface.h meshes saved with save_obj / save_off, plus hand-written PLY (ASCII, binary
// little and big endian, float and double) and STL (ASCII and binary) writers, and a few polygon
// and corner-case files. Usage: fuzz_make_seeds OUTDIR (creates OUTDIR/<target>/...).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"

namespace fs = std::filesystem;
using hcut::Mesh;

namespace {

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

template <class T>
void put(std::string& s, T v, bool big = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(b, sizeof(T));
}

std::string ply_ascii(const Mesh& m, bool dbl = false) {
  const std::string t = dbl ? "double" : "float";
  std::string s = "ply\nformat ascii 1.0\ncomment hcut seed\nelement vertex " + std::to_string(m.n_vertices()) +
                  "\nproperty " + t + " x\nproperty " + t + " y\nproperty " + t + " z\nelement face " +
                  std::to_string(m.n_faces()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  char buf[128];
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    std::snprintf(buf, sizeof buf, dbl ? "%.17g %.17g %.17g\n" : "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
    s += buf;
  }
  for (auto f : m.faces()) {
    s += "3";
    for (auto v : m.fv_range(f)) s += " " + std::to_string(v.idx());
    s += "\n";
  }
  return s;
}

std::string ply_binary(const Mesh& m, bool big, bool dbl) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(m.n_vertices()) + "\n";
  for (const char* c : {"x", "y", "z"}) s += std::string("property ") + (dbl ? "double " : "float ") + c + "\n";
  s += "element face " + std::to_string(m.n_faces()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (auto v : m.vertices())
    for (int k = 0; k < 3; ++k) {
      if (dbl)
        put<double>(s, m.point(v)[k], big);
      else
        put<float>(s, static_cast<float>(m.point(v)[k]), big);
    }
  for (auto f : m.faces()) {
    put<uint8_t>(s, 3);
    for (auto v : m.fv_range(f)) put<int32_t>(s, v.idx(), big);
  }
  return s;
}

// OFF with 6 significant digits: the pipeline seeds must stay under the target's byte cap.
std::string off_compact(const Mesh& m) {
  std::string s = "OFF\n" + std::to_string(m.n_vertices()) + " " + std::to_string(m.n_faces()) + " 0\n";
  char buf[128];
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g\n", p[0], p[1], p[2]);
    s += buf;
  }
  for (auto f : m.faces()) {
    s += "3";
    for (auto v : m.fv_range(f)) s += " " + std::to_string(v.idx());
    s += "\n";
  }
  return s;
}

std::string stl_ascii(const Mesh& m) {
  std::string s = "solid hcut\n";
  char buf[160];
  for (auto f : m.faces()) {
    s += "facet normal 0 0 0\n outer loop\n";
    for (auto v : m.fv_range(f)) {
      const auto& p = m.point(v);
      std::snprintf(buf, sizeof buf, "  vertex %.9g %.9g %.9g\n", p[0], p[1], p[2]);
      s += buf;
    }
    s += " endloop\nendfacet\n";
  }
  return s + "endsolid hcut\n";
}

std::string stl_binary(const Mesh& m) {
  std::string s(80, ' ');
  std::memcpy(s.data(), "hcut binary STL seed", 20);
  put<uint32_t>(s, static_cast<uint32_t>(m.n_faces()));
  for (auto f : m.faces()) {
    for (int k = 0; k < 3; ++k) put<float>(s, 0.f);
    for (auto v : m.fv_range(f))
      for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(m.point(v)[k]));
    put<uint16_t>(s, 0);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUTDIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"obj", "off", "ply_ascii", "ply_binary", "stl_ascii", "stl_binary", "pipeline"})
    fs::create_directories(out / d);

  // Small meshes for the loaders (every seed well under a few KB so mutations stay fast).
  std::vector<std::pair<std::string, Mesh>> small;
  small.push_back({"grid", hcut::make_grid({3, 2, 1.0, 1.0, 0.0, true})});
  small.push_back({"cube", hcut::make_cube({1, 1.0})});
  small.push_back({"cube2", hcut::make_cube({2, 1.0})});
  small.push_back({"cylinder", hcut::make_cylinder({6, 2, 1.0, 2.0})});
  small.push_back({"cone", hcut::make_cone({5, 1, 1.0, 1.0})});
  small.push_back({"torus", hcut::make_torus({6, 4, 1.0, 0.4})});
  for (const auto& [name, m] : small) {
    hcut::save_obj((out / "obj" / (name + ".obj")).string(), m);
    hcut::save_off((out / "off" / (name + ".off")).string(), m);
    write(out / "ply_ascii" / (name + ".ply"), ply_ascii(m));
    write(out / "ply_ascii" / (name + "_double.ply"), ply_ascii(m, true));
    write(out / "ply_binary" / (name + "_le.ply"), ply_binary(m, false, false));
    write(out / "ply_binary" / (name + "_be_double.ply"), ply_binary(m, true, true));
    write(out / "stl_ascii" / (name + ".stl"), stl_ascii(m));
    write(out / "stl_binary" / (name + ".stl"), stl_binary(m));
  }
  // Structured seeds of the binary targets (first byte 0: the target builds the header, fuzz_load.cpp).
  {
    const Mesh& m = small[1].second;  // the 1-cell cube: 8 vertices, 12 faces
    std::string body = ply_binary(m, false, false);
    body = body.substr(body.find("end_header\n") + 11);
    write(out / "ply_binary" / "structured_cube", std::string("\0\x08\x0c\x00", 4) + body);
    std::string stl = stl_binary(m).substr(84);
    write(out / "stl_binary" / "structured_cube", std::string(1, '\0') + stl);
  }
  // Polygon faces, comments, texture/normal indices, negative (relative) OBJ indices.
  write(out / "obj" / "quads.obj",
        "# quads\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nvt 0 0\nvn 0 0 1\n"
        "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -4 5 6 -3\n");
  write(out / "obj" / "concave.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 1 0\nv 0 2 0\nf 1 2 3 4 5\n");
  write(out / "off" / "coff_comments.off",
        "# comment\nCOFF\n# counts\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
        "0 1 0 1 1 1 255\n3 0 1 2\n3 0 2 3 1 0 0\n");
  write(out / "off" / "pentagon.off", "OFF 5 1 0\n0 0 0\n2 0 0\n2 2 0\n1 1 0\n0 2 0\n5 0 1 2 3 4\n");

  // Pipeline seeds: small closed and open meshes of genus 0..3 as OFF (the pipeline target reads OFF).
  std::vector<std::pair<std::string, Mesh>> pipe;
  pipe.push_back({"grid", hcut::make_grid({3, 3, 1.0, 1.0, 0.3, true})});
  pipe.push_back({"cube2", hcut::make_cube({2, 1.0})});
  pipe.push_back({"cylinder", hcut::make_cylinder({6, 2, 1.0, 2.0})});
  pipe.push_back({"torus", hcut::make_torus({8, 5, 1.0, 0.4})});
  pipe.push_back({"sliver_torus", hcut::make_sliver_torus({3, 4, 1.0, 0.4, 0.3, 7})});
  {
    // Two faces around an edge 1e-6 of their longest (a vertex moved onto its neighbour): mutated
    // digits of that coordinate give faces on both sides of the wavefront engine's thin-face limit.
    Mesh m = hcut::make_cylinder({6, 2, 1.0, 2.0});
    const hcut::Vec3 p6 = m.point(m.vertex_handle(6)), p12 = m.point(m.vertex_handle(12));
    m.set_point(m.vertex_handle(12), p6 + 1e-6 * (p12 - p6));
    pipe.push_back({"thin_cylinder", std::move(m)});
  }
  for (int g = 1; g <= 3; ++g) {
    hcut::GenusSurfaceOptions o;
    o.genus = g;
    o.resolution = 6;
    o.improvement_rounds = 2;
    Mesh m = hcut::make_genus_surface(o).mesh;
    pipe.push_back({"genus" + std::to_string(g), std::move(m)});
  }
  for (const auto& [name, m] : pipe) {
    const fs::path p = out / "pipeline" / (name + ".off");
    hcut::save_off(p.string(), m);
    // The pipeline target takes at most 32 KB and 1500 faces (fuzz_pipeline.cpp).
    if (slurp(p).size() > 32 * 1024) write(p, off_compact(m));
    if (slurp(p).size() > 32 * 1024 || m.n_faces() > 1500) fs::remove(p);
  }
  std::printf("seeds written to %s\n", out.c_str());
  return 0;
}
