#pragma once
// Tabu on some faces of a mesh as a mesh of their own, with the result in the whole mesh's face indices: the
// step that segmentation repeats on every region and on every union of two pieces it tries to merge.
#include <array>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"
#include "unfold/tabu.h"

namespace flowfold {

struct FaceSetNet {
  bool overlap_free = false;
  int overlaps = 0;                          ///< left by Tabu (exact)
  long iterations = 0;
  std::vector<int> faces;                    ///< the set, in increasing index
  std::vector<int> parent;                   ///< per entry of `faces`: whole-mesh parent face, -1 at a root
  std::vector<std::array<Vec2, 3>> corners;  ///< per entry of `faces`, at scale 1
  std::vector<NetPiece> pieces;              ///< whole-mesh face indices, parents first
};

/// Unfolds the faces `faces` of `mesh` (topo = build_topology(mesh): only its dual edges become hinges) with Tabu (`options`; its start_parent is ignored). `start_parent`, when
/// not empty, is indexed by whole-mesh face and gives a spanning forest of the set to start from (entries of faces
/// outside the set are not read); parents must lie in the set.
FaceSetNet unfold_face_set(const Mesh& mesh, const Topology& topo, const std::vector<int>& faces, const TabuOptions& options,
                           const std::vector<int>& start_parent = {});

/// Writes the set's parents and corners (times `net.scale`) into `net`, a net of the whole mesh.
void write_face_set(const FaceSetNet& set, Net& net);

}  // namespace flowfold
