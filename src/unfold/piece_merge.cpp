#include "unfold/piece_merge.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/work_clock.h"
#include "unfold/face_set_unfold.h"

namespace flowfold {

namespace {

struct Border {
  int a = -1, b = -1;                        // pieces, a < b
  double length = 0.0;                       // 3D length of the shared edges
  std::vector<std::array<int, 2>> hinges;    // (face of a, face of b) across each shared edge
};

std::vector<int> piece_of_faces(const Net& net) {
  std::vector<int> piece(net.num_faces(), -1);
  for (int k = 0; k < static_cast<int>(net.pieces.size()); ++k)
    for (int f : net.pieces[k].faces) piece[f] = k;
  return piece;
}

// Borders between pieces: those of a small piece first (absorbing it is cheap and usually works), then longest
// first (ties by piece indices, so the order is deterministic).
std::vector<Border> borders(const Mesh& mesh, const Topology& topo, const Net& net, const std::vector<int>& piece,
                            int small_faces) {
  std::map<std::pair<int, int>, Border> by_pair;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor[f][k];
      if (g < f || piece[f] < 0 || piece[g] < 0 || piece[f] == piece[g]) continue;
      const bool f_first = piece[f] < piece[g];
      Border& b = by_pair[{std::min(piece[f], piece[g]), std::max(piece[f], piece[g])}];
      b.a = std::min(piece[f], piece[g]);
      b.b = std::max(piece[f], piece[g]);
      b.length += (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm();
      b.hinges.push_back(f_first ? std::array<int, 2>{f, g} : std::array<int, 2>{g, f});
    }
  std::vector<Border> out;
  for (auto& [key, b] : by_pair) out.push_back(std::move(b));
  auto small = [&](const Border& x) {
    return std::min(net.pieces[x.a].faces.size(), net.pieces[x.b].faces.size()) <= std::size_t(small_faces);
  };
  std::stable_sort(out.begin(), out.end(), [&](const Border& x, const Border& y) {
    if (small(x) != small(y)) return small(x);
    return x.length > y.length;
  });
  return out;
}

// The two pieces' trees as one: b's tree rerooted at its side of the hinge, hung on a's side.
void join_trees(const Net& net, const std::array<int, 2>& hinge, std::vector<int>& start_parent,
                const NetPiece& a, const NetPiece& b) {
  for (int f : a.faces) start_parent[f] = net.parent[f];
  for (int f : b.faces) start_parent[f] = net.parent[f];
  int child = hinge[0];
  for (int f = hinge[1]; f >= 0;) {  // reverse the path from b's hinge face to b's root
    const int up = net.parent[f];
    start_parent[f] = child;
    child = f;
    f = up;
  }
}

}  // namespace

PieceMergeResult merge_pieces(const Mesh& mesh, const Topology& topo, Net& net, const PieceMergeOptions& options) {
  const double w0 = WorkClock::now();  // the budget is counted work (core/work_clock.h)
  auto seconds_left = [&] { return options.time_limit - work_seconds_since(w0); };
  PieceMergeResult result;
  std::vector<long> serial(net.pieces.size());  // a piece's identity: a merged piece is a new one
  for (std::size_t k = 0; k < serial.size(); ++k) serial[k] = static_cast<long>(k);
  long next_serial = static_cast<long>(serial.size());
  std::set<std::pair<long, long>> failed;
  std::vector<int> start_parent(mesh.num_faces(), -1);
  for (;;) {
    const std::vector<int> piece = piece_of_faces(net);
    std::vector<char> removed(net.pieces.size(), 0);
    bool merged = false;
    for (const Border& border : borders(mesh, topo, net, piece, options.small_faces)) {
      if (removed[border.a] || removed[border.b] || failed.count({serial[border.a], serial[border.b]})) continue;
      NetPiece& a = net.pieces[border.a];
      NetPiece& b = net.pieces[border.b];
      const int n = static_cast<int>(a.faces.size() + b.faces.size());
      if (options.max_faces > 0 && n > options.max_faces) continue;
      if (options.time_limit > 0.0 && seconds_left() <= 0.0) {
        result.out_of_time = true;
        break;
      }
      std::vector<int> faces = a.faces;
      faces.insert(faces.end(), b.faces.begin(), b.faces.end());
      // A small piece is hung on as it is at a few places along the border (no Tabu iteration; most that merge do so
      // there), then, where it overlaps everywhere, given small_iterations of Tabu from the middle hinge; a larger
      // union gets Tabu iterations from the middle hinge.
      const bool small = std::min(a.faces.size(), b.faces.size()) <= std::size_t(options.small_faces);
      const std::size_t hinges = small ? std::min<std::size_t>(options.small_hinges, border.hinges.size()) : 1;
      const std::size_t tries = small && options.small_iterations > 1 ? hinges + 1 : hinges;
      TabuOptions tabu = options.tabu;
      tabu.progress = nullptr;
      FaceSetNet u;
      for (std::size_t t = 0; t < tries && !u.overlap_free; ++t) {
        const std::size_t at = t < hinges ? t : (hinges - 1) / 2;
        join_trees(net, border.hinges[(2 * at + 1) * border.hinges.size() / (2 * hinges)], start_parent, a, b);
        tabu.max_iterations = !small ? std::max<long>(1, static_cast<long>(options.iterations_per_face * n))
                              : t < hinges ? 1
                                           : options.small_iterations;
        tabu.time_limit = options.time_limit > 0.0 ? std::max(1e-3, seconds_left()) : 0.0;
        ++result.attempts;
        u = unfold_face_set(mesh, topo, faces, tabu, start_parent);
      }
      if (!u.overlap_free || u.pieces.size() != 1) {
        failed.insert({serial[border.a], serial[border.b]});
        continue;
      }
      write_face_set(u, net);
      a = u.pieces.front();
      b.faces.clear();
      serial[border.a] = next_serial++;
      removed[border.b] = 1;  // a keeps its index (and its other borders, whose faces on its side stay in it)
      ++result.merges;
      merged = true;
    }
    // Drop the emptied pieces, keeping the order (and the serials) of the others.
    std::size_t kept = 0;
    for (std::size_t k = 0; k < net.pieces.size(); ++k)
      if (!net.pieces[k].faces.empty()) {
        serial[kept] = serial[k];
        if (kept != k) net.pieces[kept] = std::move(net.pieces[k]);
        ++kept;
      }
    net.pieces.resize(kept);
    serial.resize(kept);
    if (!merged || result.out_of_time) break;
  }
  return result;
}

}  // namespace flowfold
