#include "pipeline/cut_obj.h"

#include <cstdio>

#include "mesh/mesh_io.h"

namespace hcut {

void write_cut_obj(const std::string& path, const Mesh& input, const PipelineResult& result, const MethodResult& method,
                   const ParamResult* uv) {
  std::string s;
  s.reserve(64 * (input.n_vertices() + method.disk.mesh.n_vertices() + result.mesh.n_faces()));
  char buf[160];
  s += "# hcut cut mesh: v = input vertices, vt = UVs per disk vertex\n";
  for (auto v : input.vertices()) {
    const auto& p = input.point(v);
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    s += buf;
  }
  if (uv) {
    for (const auto& t : uv->uv) {
      std::snprintf(buf, sizeof buf, "vt %.17g %.17g\n", t[0], t[1]);
      s += buf;
    }
  }
  const Mesh& disk = method.disk.mesh;
  for (auto f : disk.faces()) {
    s += 'f';
    for (auto v : disk.fv_range(f)) {
      const int iv = result.input_vertex[method.disk.input_vertex[v.idx()]] + 1;
      if (uv)
        std::snprintf(buf, sizeof buf, " %d/%d", iv, v.idx() + 1);
      else
        std::snprintf(buf, sizeof buf, " %d", iv);
      s += buf;
    }
    s += '\n';
  }
  write_file_atomically(path, s);
}

}  // namespace hcut
