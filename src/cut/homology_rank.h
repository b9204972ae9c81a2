// Z2 homology rank of an edge set in the surface: the rank of the map H1(set; Z2) -> H1(M; Z2)
// induced by inclusion. Measures how many independent handle / hole loops a set of edges carries
// (issue 9; NOTES.md "What the paper's rules miss"). A cut graph of a closed genus-g surface has
// rank 2g; on a surface with b > 0 boundary loops H1 has dimension 2g + b - 1.
//
// Method (tree-cotree): a spanning forest T* of the dual graph (rooted, on a surface with boundary,
// across one boundary edge so that every face boundary is a relation) and a spanning forest T of
// the remaining edges leave L = E - T* - T - {root boundary edges}, |L| = dim H1(M). Each edge gets
// its class phi(e) in Z2^|L| (unit vector on L, 0 on T, the sum of the face's other two edges on T*),
// a linear map that kills the face boundaries and is injective on cycles mod boundaries. The set's
// cycle basis (one fundamental cycle per non-tree edge of a spanning forest of the set) is mapped
// through phi, then reduced by Gaussian elimination over GF(2) on bit sets.
// Cost: O(E * |L| / 64) time and memory, fast for 100K faces at small genus.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct HomologyBasis;  // opaque, see below

// dim H1(M; Z2) of the whole mesh (sum over components of 2g + b - 1, or 2g when closed).
int homology_dimension(const Mesh& mesh);

// Rank of H1(edge_set) -> H1(mesh), over Z2.
// Preconditions: triangle mesh; edge_set.size() == mesh.n_edges() (std::invalid_argument otherwise).
int homology_rank(const Mesh& mesh, const std::vector<uint8_t>& edge_set);

// The same for several edge sets of one mesh, sharing the per-edge classes (computed once).
class HomologyRanker {
 public:
  explicit HomologyRanker(const Mesh& mesh);
  // On connectivity the caller has built; `mesh` must outlive the ranker.
  explicit HomologyRanker(const MeshConnectivity& mesh);
  ~HomologyRanker();
  HomologyRanker(const HomologyRanker&) = delete;
  HomologyRanker& operator=(const HomologyRanker&) = delete;
  int dimension() const;
  int rank(const std::vector<uint8_t>& edge_set) const;

 private:
  HomologyBasis* basis_;
};

}  // namespace hcut
