#include "flow/intrinsic_delaunay.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace flowfold {

namespace {

// Half-edge h = 3f + k runs from corner k of face f to corner k + 1; len[h] its intrinsic length.
struct Intrinsic {
  std::vector<std::array<int, 3>> vert;
  std::vector<double> len;
  std::vector<int> twin;  // -1 on the boundary
};

int next(int h) { return h - h % 3 + (h % 3 + 1) % 3; }

// Cotangent of the corner opposite the side of length a in a triangle of sides a, b, c (0 when degenerate).
double cot_opposite(double a, double b, double c) {
  const double s = 0.5 * (a + b + c);
  const double area2 = s * (s - a) * (s - b) * (s - c);
  if (!(area2 > 0.0)) return 0.0;
  return (b * b + c * c - a * a) / (4.0 * std::sqrt(area2));
}

// cot of the corner opposite half-edge h in its face.
double cot_at(const Intrinsic& m, int h) {
  const int h1 = next(h), h2 = next(h1);
  return cot_opposite(m.len[h], m.len[h1], m.len[h2]);
}

bool is_delaunay(const Intrinsic& m, int h) {
  const int g = m.twin[h];
  if (g < 0) return true;
  return cot_at(m, h) + cot_at(m, g) >= -1e-12;
}

// Length of the other diagonal c–d of the quad a, d, b, c around the edge a–b, by laying both triangles out.
double flipped_length(const Intrinsic& m, int h) {
  const int g = m.twin[h];
  const double ab = m.len[h], bc = m.len[next(h)], ca = m.len[next(next(h))];
  const double ad = m.len[next(g)], db = m.len[next(next(g))];
  // a at the origin, b on +x; c above (face a, b, c is counter-clockwise), d below.
  const double cx = (ab * ab + ca * ca - bc * bc) / (2.0 * ab);
  const double cy = std::sqrt(std::max(0.0, ca * ca - cx * cx));
  const double dx = (ab * ab + ad * ad - db * db) / (2.0 * ab);
  const double dy = -std::sqrt(std::max(0.0, ad * ad - dx * dx));
  return std::hypot(cx - dx, cy - dy);
}

// Replaces edge a–b (faces a,b,c and b,a,d) by c–d (faces a,d,c and d,b,c). Twins of the moved half-edges follow.
void flip(Intrinsic& m, int h) {
  const int g = m.twin[h];
  const int A = h / 3, B = g / 3;
  const int h1 = next(h), h2 = next(h1), g1 = next(g), g2 = next(g1);
  const int a = m.vert[A][h % 3], b = m.vert[A][h1 % 3], c = m.vert[A][h2 % 3], d = m.vert[B][g2 % 3];
  const double L = flipped_length(m, h);
  struct Side {
    double len;
    int twin;
  };
  const Side s_bc{m.len[h1], m.twin[h1]}, s_ca{m.len[h2], m.twin[h2]}, s_ad{m.len[g1], m.twin[g1]},
      s_db{m.len[g2], m.twin[g2]};
  m.vert[A] = {a, d, c};
  m.vert[B] = {d, b, c};
  const auto set = [&](int slot, const Side& s) {
    m.len[slot] = s.len;
    m.twin[slot] = s.twin;
    if (s.twin >= 0) m.twin[s.twin] = slot;
  };
  set(3 * A + 0, s_ad);   // a -> d
  set(3 * A + 2, s_ca);   // c -> a
  set(3 * B + 0, s_db);   // d -> b
  set(3 * B + 1, s_bc);   // b -> c
  m.len[3 * A + 1] = L;   // d -> c
  m.len[3 * B + 2] = L;   // c -> d
  m.twin[3 * A + 1] = 3 * B + 2;
  m.twin[3 * B + 2] = 3 * A + 1;
}

}  // namespace

SparseMatrix intrinsic_delaunay_laplacian(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces,
                                          IntrinsicDelaunayReport* report) {
  Intrinsic m;
  const int nf = static_cast<int>(faces.size());
  m.vert.resize(faces.size());
  m.len.resize(3 * faces.size());
  m.twin.assign(3 * faces.size(), -1);
  std::map<std::pair<int, int>, int> by_ends;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = faces[f][k], j = faces[f][(k + 1) % 3];
      m.vert[f][k] = i;
      m.len[3 * f + k] = (positions[j] - positions[i]).norm();
      by_ends.emplace(std::pair{i, j}, 3 * f + k);
    }
  for (int h = 0; h < 3 * nf; ++h) {
    const auto it = by_ends.find({m.vert[h / 3][(h % 3 + 1) % 3], m.vert[h / 3][h % 3]});
    if (it != by_ends.end()) m.twin[h] = it->second;
  }

  // Flip until every edge is Delaunay (always reached: each flip lowers the Dirichlet energy's bound, Bobenko &
  // Springborn); the budget only guards against rounding cycling between two nearly co-circular quads.
  std::vector<int> stack;
  std::vector<char> queued(3 * faces.size(), 1);
  for (int h = 3 * nf - 1; h >= 0; --h) stack.push_back(h);
  IntrinsicDelaunayReport r;
  const long budget = 50L * nf + 1000;
  while (!stack.empty()) {
    const int h = stack.back();
    stack.pop_back();
    queued[h] = 0;
    const int g = m.twin[h];
    if (g < 0 || is_delaunay(m, h)) continue;
    const int c = m.vert[h / 3][next(next(h)) % 3], d = m.vert[g / 3][next(next(g)) % 3];
    if (c == d) continue;  // a degree-2 vertex: the flip would join it to itself
    if (r.flips >= budget) {
      r.complete = false;
      break;
    }
    flip(m, h);
    ++r.flips;
    for (int f : {h / 3, g / 3})
      for (int k = 0; k < 3; ++k) {
        const int e = 3 * f + k;
        if (!queued[e]) {
          queued[e] = 1;
          stack.push_back(e);
        }
      }
  }
  if (report) *report = r;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * faces.size());
  for (int h = 0; h < 3 * nf; ++h) {
    const int i = m.vert[h / 3][h % 3], j = m.vert[h / 3][(h % 3 + 1) % 3];
    const double w = 0.5 * cot_at(m, h);  // this face's share of edge i–j's weight
    triplets.emplace_back(i, j, w);
    triplets.emplace_back(j, i, w);
    triplets.emplace_back(i, i, -w);
    triplets.emplace_back(j, j, -w);
  }
  const auto n = static_cast<Eigen::Index>(positions.size());
  SparseMatrix L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

}  // namespace flowfold
