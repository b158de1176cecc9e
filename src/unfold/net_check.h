#pragma once
// Independent validation of a net, for tests, the benchmark and debugging: recomputes everything from the
// mesh and the net's own numbers (no state shared with the solver).
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

struct NetCheckOptions {
  double length_tolerance = 1e-9;  ///< relative: |len2D − scale·len3D| <= tol · scale·len3D
  bool count_overlaps = true;      ///< brute-force overlap count (O(n²) box tests per piece)
};

struct NetCheck {
  bool ok = true;                       ///< no problem found (overlaps == net.overlaps included)
  std::vector<std::string> problems;    ///< human-readable, first few of each kind
  int overlaps = -1;                    ///< brute-force count of overlapping pairs within pieces (-1: not counted)
  double max_length_error = 0.0;        ///< largest relative edge length error
  int mirrored = 0;                     ///< faces not counter-clockwise in 2D
};

/// Checks: sizes agree; every face in exactly one piece, parents listed before children, the piece root has
/// parent −1 and every other face's parent is in its piece; each child shares an edge with its parent in 3D
/// (a dual edge of `topo`) and in 2D (same endpoints within the tolerance); every 2D edge has its 3D length
/// × scale (within net.flat_length_error when flat faces were flattened); every face of nonzero area is CCW (exact orientation); the brute-force overlap count equals
/// net.overlaps. Positions are net.positions, faces are mesh.faces.
NetCheck check_net(const Mesh& mesh, const Topology& topo, const Net& net, const NetCheckOptions& options = {});

}  // namespace flowfold
