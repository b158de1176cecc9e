#pragma once
// A net: the unfold tree of every piece and the 2D corners of every face, in model units.
// The layout stage reads only this (and the mesh); the JSON writer turns it into the flowfold-net format.
#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// One connected piece of the net.
struct NetPiece {
  int root = -1;            ///< mesh face index of the piece's root
  std::vector<int> faces;   ///< mesh face indices of the piece, parents before children
};

/// Where an approximated net's shape comes from (paper §4): step `step` of a flow's `steps`.
struct NetApproximation {
  std::string flow;          ///< the flow's name, e.g. "ccf2"
  int step = 0, steps = 0;   ///< 0 would be the input itself
  double hausdorff = 0.0;    ///< symmetric Hausdorff distance to the input / its bounding-box diagonal
};

/// Face indices are mesh face indices (0..#F-1); `Mesh::face_id` maps them to input ids for output.
struct Net {
  std::vector<Vec3> positions;                 ///< #V the 3D shape that was unfolded (input or approximation)
  std::vector<int> parent;                     ///< #F face this one hinges on (shares an edge), -1 at a root
  std::vector<std::array<Vec2, 3>> corners;    ///< #F 2D corners, same order as mesh.faces[f], counter-clockwise
  std::vector<NetPiece> pieces;
  int overlaps = 0;                            ///< overlapping face pairs left (0 for a valid net)
  std::string method = "tabu";                 ///< route that produced it: tabu, ccf2, ..., segmentation
  bool approximated = false;
  NetApproximation approximation;              ///< set when approximated
  double scale = 1.0;                          ///< corners = scale × isometric image of positions
  /// #F (or empty) the model's flat face each triangle belongs to (unfold/flat_regions.h), -1 for a triangle that
  /// is a face alone. Tells layout and the figures which cuts run inside a flat face.
  std::vector<int> face_region;
  /// Largest relative change of an edge length from laying a flat face's triangles in one plane (0 for faces
  /// that are exactly planar; at most 1 - cos of the flatness tolerance); a face hinged on such an edge is
  /// scaled with it, so this bounds every edge's error.
  double flat_length_error = 0.0;

  int num_faces() const { return static_cast<int>(parent.size()); }
};

}  // namespace flowfold
