#pragma once
// Thin-walled parts: a building's outer walls modelled as one solid a few units thick round its rooms, with
// window openings; a rail modelled as both faces of one sheet. No principal axis makes them a plate (thin_parts.h), yet
// printed they are a millimetre thick, their rims strips no tab fits on (assimp's regr01: most of its tabs
// left out are on its outer wall). A papercrafter makes such a part from one layer of card: its outer skin.
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// The faces of a thin-walled part to keep: its outer skin. `faces` (in increasing order) is one consistently
/// oriented component of `mesh` (closed, or open only where a non-manifold edge was split; its signed volume says which way is in).
/// - A face is a wall face when the ray from its centroid into the part meets a face facing back (within 30°)
///   no farther than `max_thickness` nor than 1.5 × the wall's area-weighted median thickness (a window's reveal,
///   crossed lengthwise to the next window, is no wall). Wall faces hold at least 75 % of the part's area.
/// - Outer wall faces: at least 3 of 5 rays outward (along the normal and tilted 30° four ways) leave the part.
///   A room's side of a wall looks at the other walls, the floor or the roof.
/// - Skins are outer wall faces joined across edges. Where both sides of a wall are outer, the larger skin is
///   kept. A part whose outer wall faces face their own skin (a beam, a tube) is no wall.
/// - The kept skins hold 20–70 % of the part's area, and bend only at corners (over 40°) on 95 % of their inner
///   edges' length, unless the walls are under a tenth of the limit (one sheet modelled on both faces): a curved
///   casing's open skin is a long-bordered surface Tabu seldom unfolds in its time.
/// Empty when the part is not thin-walled so, or has more than 6 000 faces (the rays are tested against every
/// face). `thickness`, when given, is set to the thickest wall kept. Deterministic.
std::vector<int> outer_skin(const Mesh& mesh, const std::vector<int>& faces, double max_thickness,
                            double* thickness = nullptr);

}  // namespace flowfold
