#pragma once
// Flat regions: the planar faces of the model as a builder sees them (a cube's square is two triangles, a
// cylinder's cap a fan). A region is a maximal edge-connected set of triangles that all lie within a small
// angle of one plane (tested against that plane, not pairwise, so a gently curved surface does not chain
// into one "flat" face). The unfold engine keeps each region whole: a spanning tree of its inner edges is
// locked (always hinges), and its faces are placed as one rigid polygon, so the region's other inner edges
// (closed cuts) land exactly on themselves in 2D.
// Face indices are mesh face indices; edge k of f runs from corner k to corner k+1 (mesh/topology.h).
#include <array>
#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/placement.h"

namespace flowfold {

struct FlatRegionOptions {
  /// Every triangle of a region lies within this angle of the region's plane (degrees): its normal is within the
  /// angle of the plane's (a near-degenerate sliver: its corners within sin(angle) × its longest edge of the
  /// plane). 0.5° is far above the noise of float32 CAD exports, keeps the bends inside a region (at most 1°)
  /// well below the 3° under which layout draws no fold, and leaves scans nearly free: at 1° the bunny's 3 674
  /// triangles held 311 accidental "flat faces" of two triangles, and Tabu needed 12× the iterations.
  double angle_deg = 0.5;
  /// An input polygon (OBJ/PLY/OFF face of more than three corners) whose triangles all lie within this angle
  /// of its own plane enters a region whole, even where a single triangle of it would not pass.
  double polygon_angle_deg = 1.5;
};

struct FlatRegion {
  std::vector<int> faces;  ///< mesh faces, seed first (the largest), then breadth-first
  Vec3 normal;             ///< unit normal of the plane (the seed's, area-weighted over its polygon)
  Vec3 origin;             ///< a point of the plane
  double area = 0.0;
};

/// Regions of one mesh. Only regions of two or more triangles are listed; other faces have region −1.
struct FlatRegions {
  std::vector<int> region;                     ///< #F region index, −1 for a face that is a region alone
  std::vector<FlatRegion> regions;
  std::vector<std::array<char, 3>> locked;     ///< #F×3: edge k of f is a locked hinge (a region's spanning tree)
  std::vector<Corners2> canonical;             ///< #F corners in the region's plane frame (regions only)
  std::vector<Triangle> faces;                 ///< #F the mesh's faces (vertex ids for the rigid placement)
  double max_length_error = 0.0;               ///< largest relative change of an edge length by the projection

  int num_faces() const { return static_cast<int>(region.size()); }
  bool empty() const { return regions.empty(); }
  /// Whether f and g are two faces of the same region.
  bool same_region(int f, int g) const { return region[f] >= 0 && region[f] == region[g]; }
  /// Whether edge k of f lies inside a region (both its faces in it).
  bool inner_edge(const Topology& topo, int f, int k) const {
    const int g = topo.neighbor[f][k];
    return g >= 0 && same_region(f, g);
  }
};

/// Finds the flat regions of `mesh`. Deterministic. O(F log F).
FlatRegions find_flat_regions(const Mesh& mesh, const Topology& topo, const FlatRegionOptions& options = {});

/// `flat` with the given regions dissolved: their triangles become free faces (region −1, no locked edge).
FlatRegions without_regions(const FlatRegions& flat, const std::vector<int>& regions);

/// The forest `parent` changed as little as possible to contain every locked edge: locked edges first, then
/// `parent`'s own links (in face order) where they join two parts, each component rooted where `parent` roots
/// it. Returns `parent` itself when it already holds them all.
std::vector<int> with_locked_edges(const Topology& topo, const FlatRegions& flat, const std::vector<int>& parent);

/// Places the faces of flat regions rigidly during one traversal of a tree: the first face of a region that
/// is placed (hinged on a face outside it, or a root) fixes the region's rigid frame, with the two hinge corners
/// kept bit for bit; every other face of the region then takes its corners from that frame, so corners shared
/// inside the region are the very same doubles whichever chain of hinges reached them. Faces outside regions
/// keep the corners they were placed with. \pre each region is reached in one traversal (locked edges kept).
class FlatPlacer {
 public:
  explicit FlatPlacer(std::shared_ptr<const FlatRegions> flat = nullptr);
  bool active() const { return flat_ != nullptr && !flat_->empty(); }
  /// Starts a traversal: every region's frame is forgotten.
  void begin() { ++now_; }
  /// The corners face f gets, given those it was placed with hinged across its edge `k` (-1: as a root).
  Corners2 place(int f, int k, const Corners2& hinged);

 private:
  struct Frame {
    double c = 1, s = 0;  // rotation
    Vec2 t;               // translation
    int va = -1, vb = -1; // the entry hinge's vertices, kept exactly at pa, pb
    Vec2 pa, pb;
  };
  std::shared_ptr<const FlatRegions> flat_;
  std::vector<unsigned> stamp_;
  std::vector<Frame> frame_;
  unsigned now_ = 1;
};

}  // namespace flowfold
