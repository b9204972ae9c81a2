// Shared pieces of the libFuzzer targets: the input bytes go to a temporary file with the format's
// extension (load_mesh picks the reader by extension) and the loaded mesh is checked for the
// invariants load_mesh promises. Anything but a valid mesh or an hcut::InputError is a crash.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"

namespace hcut::fuzz {

// One file per process and extension (libFuzzer runs inputs one after another in a process).
inline std::string temp_path(const char* ext) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/hcut-fuzz-" + std::to_string(::getpid()) + "." + ext;
}

inline void write_bytes(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

[[noreturn]] inline void violated(const char* what) {
  std::fprintf(stderr, "load_mesh invariant violated: %s\n", what);
  std::abort();
}

// What load_mesh promises about a mesh it returns.
inline void check_loaded(const Mesh& m, const LoadReport& rep) {
  if (static_cast<int>(m.n_vertices()) != rep.input_vertices) violated("vertex count differs from the file's");
  if (rep.face_origin.size() != m.n_faces()) violated("face_origin has one entry per face");
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) violated("non-finite coordinate");
  }
  for (auto f : m.faces()) {
    int n = 0, c[3] = {-1, -1, -1};
    for (auto v : m.fv_range(f)) {
      if (n < 3) c[n] = v.idx();
      ++n;
    }
    if (n != 3) violated("a face is not a triangle");
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) violated("a face repeats a vertex");
    const int o = rep.face_origin[f.idx()];
    if (o < 0 || o >= rep.input_faces) violated("face_origin out of range");
  }
  for (auto v : m.vertices())
    if (!m.is_manifold(v)) violated("non-manifold vertex");
  const Topology t = compute_topology(m);
  if (t.euler != t.vertices - t.edges + t.faces) violated("euler != V - E + F");
}

// Loads `data` as a file with extension `ext`; returns normally on success or InputError.
inline void load_and_check(const uint8_t* data, size_t size, const char* ext) {
  const std::string path = temp_path(ext);
  write_bytes(path, data, size);
  try {
    LoadReport rep;
    const Mesh m = load_mesh(path, &rep);
    check_loaded(m, rep);
  } catch (const InputError& e) {
    // The promised refusal. Its message must name the file.
    if (std::string(e.what()).rfind(path, 0) != 0) violated("InputError message does not start with the path");
  }
  std::remove(path.c_str());
}

// The small-mesh targets (fuzz_pipeline, fuzz_geodesic): `data` as an OFF file of at most
// max_bytes, loaded and checked; true with the mesh when it loads and has 1 to max_faces faces
// (false for anything else, a refusal included).
inline bool load_small_off(const uint8_t* data, size_t size, size_t max_bytes, size_t max_faces, Mesh& mesh) {
  if (size > max_bytes) return false;
  const std::string path = temp_path("off");
  write_bytes(path, data, size);
  try {
    LoadReport rep;
    mesh = load_mesh(path, &rep);
    check_loaded(mesh, rep);
  } catch (const InputError&) {
    std::remove(path.c_str());
    return false;
  }
  std::remove(path.c_str());
  return mesh.n_faces() > 0 && mesh.n_faces() <= max_faces;
}

// The FNV-1a hash of the input: the small-mesh targets pick their source vertex with it.
inline uint32_t input_hash(const uint8_t* data, size_t size) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return h;
}

}  // namespace hcut::fuzz
