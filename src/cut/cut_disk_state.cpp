#include "cut/detail/cut_disk_state.h"

#include <algorithm>
#include <stdexcept>

#include "cut/disk_check.h"
#include "mesh/errors.h"

namespace hcut::detail {

// Halfedge h = 2e + s lies in face a_.edge_face[h]; its from-vertex is a_.edge_vertex[h].

CutDiskState::CutDiskState(const MeshConnectivity& mesh, std::vector<uint8_t> in_cut)
    : a_(mesh), in_cut_(std::move(in_cut)) {
  const int ne = a_.n_edges, nv = a_.n_vertices;
  if (static_cast<int>(in_cut_.size()) != ne) throw std::invalid_argument("CutDiskState: one flag per edge expected");
  has_face_.assign(nv, 0);
  for (int h = 0; h < 2 * ne; ++h)
    if (a_.edge_face[h] >= 0) has_face_[a_.edge_vertex[h]] = 1;
  boundary_.assign(ne, 0);
  cutb_.assign(ne, 0);
  valence_.assign(nv, 0);
  vertex_mark_.assign(nv, 0);
  for (int e = 0; e < ne; ++e) {
    boundary_[e] = a_.is_boundary_edge(e);
    boundary_edges_ += boundary_[e];
    cutb_[e] = in_cut_[e] || boundary_[e];
    if (cutb_[e]) ++valence_[a_.edge_vertex[2 * e]], ++valence_[a_.edge_vertex[2 * e + 1]];
    cut_interior_ += in_cut_[e] && !boundary_[e];
    if (in_cut_[e]) cut_list_.push_back(e);
  }
  cut_list_clean_ = true;
}

const std::vector<int>& CutDiskState::cut_edges() {
  if (!cut_list_clean_) {
    std::sort(cut_list_.begin(), cut_list_.end());
    cut_list_.erase(std::unique(cut_list_.begin(), cut_list_.end()), cut_list_.end());
    cut_list_.erase(std::remove_if(cut_list_.begin(), cut_list_.end(), [&](int e) { return !in_cut_[e]; }),
                    cut_list_.end());
    cut_list_clean_ = true;
  }
  return cut_list_;
}

void CutDiskState::set_cut(int e, bool c) {
  if (static_cast<bool>(in_cut_[e]) == c) return;
  in_cut_[e] = c;
  cut_list_clean_ = false;
  if (c) cut_list_.push_back(e);
  if (boundary_[e]) return;  // an input boundary edge is opened whether in the cut or not
  cutb_[e] = c;
  const int d = c ? 1 : -1;
  valence_[a_.edge_vertex[2 * e]] += d;
  valence_[a_.edge_vertex[2 * e + 1]] += d;
  cut_interior_ += d;
}

int CutDiskState::boundary_loop_size(int h0) const {
  const int limit = 2 * a_.n_edges;
  int size = 0, h = h0;
  do {
    int n = a_.halfedge_next[h];
    while (!cutb_[n >> 1]) n = a_.halfedge_next[n ^ 1];
    h = n;
  } while (++size <= limit && h != h0);
  return size;
}

bool CutDiskState::opens_to_disk_whole() const { return check_cut_opens_to_disk(a_, in_cut_).is_disk(); }

bool CutDiskState::locally_opens_to_disk(int euler_change) {
  if (euler_change != 0) return false;
  const int* ev = a_.edge_vertex.data();
  for (int v : changed_vertices_)
    for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
      const int e = a_.vertex_edges[k];
      if (in_cut_[e] && !boundary_[e] && valence_[ev[2 * e]] == 1 && valence_[ev[2 * e + 1]] == 1) return false;
    }
  int start = -1;
  for (int e : cut_list_)
    if (cutb_[e]) {
      start = a_.edge_face[2 * e] >= 0 ? 2 * e : 2 * e + 1;
      break;
    }
  if (start < 0) return false;  // nothing is cut: the closed mesh itself, no boundary loop
  return boundary_loop_size(start) == 2 * cut_interior_ + boundary_edges_;
}

bool CutDiskState::replace(const std::vector<int>& old_path, const std::vector<int>& new_path) {
  changed_vertices_.clear();
  auto touch = [&](int e) {
    for (int v : {a_.edge_vertex[2 * e], a_.edge_vertex[2 * e + 1]})
      if (!vertex_mark_[v]) vertex_mark_[v] = 1, changed_vertices_.push_back(v);
  };
  for (int e : old_path) touch(e);
  for (int e : new_path) touch(e);
  auto closed_fans = [&]() {
    int n = 0;
    for (int v : changed_vertices_) n += valence_[v] == 0 && has_face_[v];
    return n;
  };
  const int fans_before = closed_fans(), cut_interior_before = cut_interior_;
  for (int e : old_path) set_cut(e, false);
  for (int e : new_path) set_cut(e, true);
  const int euler_change = (cut_interior_ - cut_interior_before) + (closed_fans() - fans_before);
  const bool ok = locally_opens_to_disk(euler_change);
  for (int v : changed_vertices_) vertex_mark_[v] = 0;
  if (cross_check && ok != opens_to_disk_whole())
    throw AlgorithmError("loop shortening: the local disk test disagrees with the whole-mesh test");
  if (!ok) {
    for (int e : new_path) set_cut(e, false);
    for (int e : old_path) set_cut(e, true);
  }
  return ok;
}

}  // namespace hcut::detail
