#pragma once
// Parts thinner than paper can fold: a building's walls, floors and rafters modelled as plates a millimetre
// thick at the printed size. Folded as boxes they are strips of a millimetre, with edges no tab or id fits on
// (assimp's regr01: 63 % of its glued edges with a tab, 60 % of its ids over lines). A papercrafter cuts such
// a part from card as one flat sheet: its widest side.
#include <string>

#include "mesh/mesh.h"

namespace flowfold {

struct ThinPartsReport {
  int parts = 0;         ///< components printed as their widest side
  int shells = 0;        ///< thin-walled components printed as their outer skin (thin_shells.h)
  int faces_removed = 0; ///< their other faces (rims and the far side)
  double thickest = 0;   ///< the thickest of them, model units
};

/// `mesh` with every plate-like component (not debris: 10 faces or 0.1 % of the area) thinner than
/// `max_thickness` (model units) replaced by its widest side: the faces facing one way along the component's
/// thinnest principal axis (within 10°), taken when they hold at least a quarter of its area and the opposite
/// side nearly as much, and the part is at most 0.9 times as thick as it is wide (a plate or a flat beam, not a
/// tube, a wedge or a lump); the side with more area (the + side on a tie). Outline edges with another corner of the outline on them (T-junctions) are
/// split there; a part whose side's outline still touches itself is left alone, as are one-sided parts. The result is validated as on
/// loading; should it not be unfoldable, `mesh` comes back unchanged (report empty). A closed part that is no
/// plate but thin-walled (a band of walls round a house) keeps only its outer skin (outer_skin). Deterministic.
Mesh flatten_thin_parts(const Mesh& mesh, double max_thickness, ThinPartsReport& report);

}  // namespace flowfold
