#include "mesh/generators_more.h"

#include <cmath>
#include <map>
#include <numbers>

#include "mesh/generators.h"

namespace flowfold {

Mesh make_voxel_surface(int nx, int ny, int nz, const std::vector<char>& occupied) {
  auto filled = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return false;
    return occupied[(static_cast<size_t>(z) * ny + y) * nx + x] != 0;
  };
  Mesh mesh;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](int x, int y, int z) {
    auto [it, inserted] = index.try_emplace({x, y, z}, mesh.num_vertices());
    if (inserted) mesh.positions.emplace_back(x, y, z);
    return it->second;
  };
  // For each axis d and direction s, the exposed face's four corners in counter-clockwise order seen from outside.
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        if (!filled(x, y, z)) continue;
        for (int d = 0; d < 3; ++d)
          for (int s : {-1, 1}) {
            std::array<int, 3> n{x, y, z};
            n[d] += s;
            if (filled(n[0], n[1], n[2])) continue;
            const int a = (d + 1) % 3, b = (d + 2) % 3;
            std::array<int, 3> base{x, y, z};
            if (s > 0) base[d] += 1;
            std::array<std::array<int, 3>, 4> q;
            for (int k = 0; k < 4; ++k) q[k] = base;
            q[1][a] += 1;
            q[2][a] += 1;
            q[2][b] += 1;
            q[3][b] += 1;
            // (a, b, d) is right-handed, so q is counter-clockwise seen from +d; reverse for the -d side.
            if (s < 0) std::swap(q[1], q[3]);
            int v[4];
            for (int k = 0; k < 4; ++k) v[k] = vertex(q[k][0], q[k][1], q[k][2]);
            mesh.add_face(v[0], v[1], v[2]);
            mesh.add_face(v[0], v[2], v[3]);
          }
      }
  return mesh;
}

Mesh make_double_torus() {
  const int nx = 5, ny = 3, nz = 1;
  std::vector<char> occ(nx * ny * nz, 1);
  occ[1 * nx + 1] = 0;
  occ[1 * nx + 3] = 0;
  return make_voxel_surface(nx, ny, nz, occ);
}

Mesh side_by_side(const Mesh& a, const Mesh& b, const Vec3& offset) {
  Mesh out = a;
  const int nv = out.num_vertices();
  for (const Vec3& p : b.positions) out.positions.push_back(p + offset);
  for (const Triangle& t : b.faces) out.add_face(t[0] + nv, t[1] + nv, t[2] + nv);
  return out;
}

Mesh make_two_spheres(int subdivisions) {
  const Mesh a = make_icosphere(subdivisions);
  return side_by_side(a, a, Vec3(3, 0, 0));
}

Mesh make_mobius_strip(int n) {
  Mesh mesh;
  const double pi = std::numbers::pi;
  for (int i = 0; i < n; ++i) {
    double u = 2 * pi * i / n;
    for (double w : {-0.3, 0.3}) {
      double r = 1 + w * std::cos(u / 2);
      mesh.positions.emplace_back(r * std::cos(u), r * std::sin(u), w * std::sin(u / 2));
    }
  }
  for (int i = 0; i < n; ++i) {
    int a = 2 * i, b = 2 * i + 1;
    // The last strip joins the first with a half twist: inner and outer rows swap.
    int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    mesh.add_face(a, c, d);
    mesh.add_face(a, d, b);
  }
  return mesh;
}

}  // namespace flowfold
