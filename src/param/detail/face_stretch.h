// The stretch of every face of a map, computed once and read twice by the stretch reweighting:
// for the mesh's metrics (compute_stretch) and for the vertex stretch sigma(v) of the next
// reweighting (vertex_stretch), which would otherwise evaluate every face again for the same UVs.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "param/detail/disk_tables.h"
#include "param/detail/pass_worker.h"
#include "param/param_result.h"
#include "param/stretch.h"

namespace hcut::detail {

// triangle_stretch() in two parts: what depends on the 3D triangle alone (its area and
// degeneracy), and the rest, given those (the same values as triangle_stretch()).
void triangle_surface(const Vec3& q1, const Vec3& q2, const Vec3& q3, double& area3d, bool& degenerate3d);
TriangleStretch triangle_stretch_on_surface(const Vec3& q1, const Vec3& q2, const Vec3& q3, const Vec2& p1,
                                            const Vec2& p2, const Vec2& p3, double area3d, bool degenerate3d);

// triangle_stretch() of every face, by face index, into `faces` (its storage reused). Throws
// std::invalid_argument (naming `caller`) when uv.size() != disk.n_vertices() or a face is not a
// triangle. `threads`: halves of the faces on two threads (the same values).
void face_stretches(const Mesh& disk, const std::vector<Vec2>& uv, const char* caller,
                    std::vector<TriangleStretch>& faces, const PassThreads& threads = {});
// The same with the disk's face tables (disk_tables(disk)), for a caller that evaluates many maps.
void face_stretches(const Mesh& disk, const DiskTables& tables, const std::vector<Vec2>& uv, const char* caller,
                    std::vector<TriangleStretch>& faces, const PassThreads& threads = {});
std::vector<TriangleStretch> face_stretches(const Mesh& disk, const std::vector<Vec2>& uv, const char* caller,
                                            const PassThreads& threads = {});

// compute_stretch()'s metrics from the faces' stretch; without per_face, face_l2 and face_linf stay
// empty (the other values are the same).
StretchMetrics stretch_metrics(const std::vector<TriangleStretch>& faces, bool per_face = true);

// vertex_stretch()'s sigma from the faces' stretch.
std::vector<double> vertex_stretch_of(const Mesh& disk, const std::vector<TriangleStretch>& faces);
// The same from the disk's face table (disk_tables(disk); of a triangle mesh).
std::vector<double> vertex_stretch_of(const Mesh& disk, const DiskTables& tables,
                                      const std::vector<TriangleStretch>& faces);

}  // namespace hcut::detail
