#include "approx/simplify_outcome.h"

#include "mesh/topology.h"

namespace flowfold {

SplitSimplification simplify_split_outcome(Mesh& mesh, UnfoldOutcome& outcome, const SimplifyForUnfoldingOptions& options) {
  std::vector<int> component;
  const int parts = face_components(build_topology(mesh.num_vertices(), mesh.faces), component);
  SplitSimplification done;
  if (outcome.net.overlaps == 0 && static_cast<int>(outcome.net.pieces.size()) <= parts) return done;
  SimplifyForUnfoldingResult r = simplify_for_unfolding(mesh, options);
  if (r.clock_stopped) done.clock_warning = "simplify: " + r.note;
  if (!r.found) {
    outcome.notes.push_back("simplify: no single piece per part (" + r.note + ")");
    return done;
  }
  UnfoldOutcome simplified;
  simplified.net = std::move(r.net);
  simplified.overlap_free = true;
  simplified.iterations = outcome.iterations + r.iterations;
  simplified.seconds = outcome.seconds + r.seconds;
  simplified.notes = std::move(outcome.notes);
  const std::string instead = "one piece per part instead of " + std::to_string(outcome.net.pieces.size()) + " pieces";
  if (r.approximated) {
    simplified.approximated = true;
    simplified.flow = "simplify";
    simplified.step = simplified.net.approximation.step;  // the round whose shape is unfolded
    simplified.steps = simplified.net.approximation.steps;
    // Over the diagonal of the shape the main job goes on with, which its printed distance is scaled by (the
    // route's figure is over the input's; the border drawn in makes the shape a little smaller).
    const double diagonal = bounding_box(r.mesh.positions).diagonal();
    simplified.hausdorff = diagonal > 0.0 ? r.hausdorff * bounding_box(mesh.positions).diagonal() / diagonal : r.hausdorff;
    simplified.net.approximation.hausdorff = simplified.hausdorff;
    simplified.notes.push_back("simplify: " + std::to_string(r.faces_before) + " -> " + std::to_string(r.faces_after) +
                               " faces in " + std::to_string(r.rounds) + " rounds, " + instead);
  } else {  // its own Tabu run unfolded the shape as it is: the exact net is better than any approximation
    simplified.notes.push_back("simplify: the shape unfolded unchanged, " + instead);
  }
  mesh = std::move(r.mesh);
  outcome = std::move(simplified);
  done.replaced = true;
  return done;
}

}  // namespace flowfold
