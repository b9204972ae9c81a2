// The one mesh type of hcut: an OpenMesh triangle mesh with double-precision points.
//
// Vertex, edge, face and halfedge indices (handle.idx()) are the only numbering in the engine; the
// loaders keep the input file's vertex order, so vertex index i is the file's vertex i.
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace hcut {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using Vec3 = OpenMesh::Vec3d;
using Vec2 = OpenMesh::Vec2d;

}  // namespace hcut
