#include "unfold/hard_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/random.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"

namespace flowfold {

namespace {

// Taubin's λ|μ smoothing (alternating shrink and inflate steps of the umbrella operator): rounds voxel
// staircases into smooth tubes without the shrinking of plain Laplacian smoothing. Topology is unchanged.
void taubin_smooth(Mesh& mesh, int rounds) {
  std::vector<std::vector<int>> ring(mesh.positions.size());
  for (const auto& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  std::vector<Vec3> next(mesh.positions.size());
  for (int i = 0; i < 2 * rounds; ++i) {
    const double step = i % 2 == 0 ? 0.5 : -0.53;
    for (size_t v = 0; v < ring.size(); ++v) {
      Vec3 mean = Vec3::Zero();
      for (int w : ring[v]) mean += mesh.positions[w];
      next[v] = ring[v].empty() ? mesh.positions[v]
                                : mesh.positions[v] + step * (mean / static_cast<double>(ring[v].size()) - mesh.positions[v]);
    }
    mesh.positions.swap(next);
  }
}

}  // namespace

Mesh make_spiky_sphere(int subdivisions, double spike_fraction, double spike_height, std::uint64_t seed) {
  Mesh mesh = make_icosphere(subdivisions);
  Rng rng(seed);
  for (auto& p : mesh.positions) {
    const bool spike = rng.uniform() < spike_fraction;
    const double u = rng.uniform();
    if (spike) p *= 1.0 + spike_height * u * u;
  }
  return mesh;
}

Mesh make_bumpy_sphere(int subdivisions, double amplitude, double frequency) {
  Mesh mesh = make_icosphere(subdivisions);
  for (auto& p : mesh.positions) {
    const double r = 1.0 + amplitude * std::sin(frequency * p.x()) * std::sin(frequency * p.y()) *
                               std::sin(frequency * p.z());
    p *= r;
  }
  return mesh;
}

Mesh make_grid(int nx, int ny) {
  Mesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.positions.emplace_back(i, j, 0.0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      mesh.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return mesh;
}

Mesh make_pillow(int nx, int ny) {
  Mesh mesh = make_grid(nx, ny);
  // Bottom vertices: the boundary ones are shared, the interior ones are copies at the same positions.
  std::vector<int> bottom(mesh.positions.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int v = j * (nx + 1) + i;
      const bool boundary = i == 0 || j == 0 || i == nx || j == ny;
      if (boundary) {
        bottom[v] = v;
      } else {
        bottom[v] = static_cast<int>(mesh.positions.size());
        mesh.positions.push_back(mesh.positions[v]);
      }
    }
  const int top_faces = mesh.num_faces();
  for (int f = 0; f < top_faces; ++f) {
    const Triangle t = mesh.faces[f];
    mesh.add_face(bottom[t[0]], bottom[t[2]], bottom[t[1]]);  // reversed: faces −z
  }
  return mesh;
}

Mesh make_grid_cube(int k) {
  Mesh mesh;
  std::map<std::array<int, 3>, int> vertex;
  auto vid = [&](const std::array<int, 3>& p) {
    auto [it, fresh] = vertex.emplace(p, mesh.num_vertices());
    if (fresh) mesh.positions.emplace_back(p[0], p[1], p[2]);
    return it->second;
  };
  // Each side: the fixed axis `a` at 0 or k, and two in-plane axes (u, w) with u × w pointing outward.
  for (int a = 0; a < 3; ++a)
    for (int hi = 0; hi < 2; ++hi) {
      int u = (a + 1) % 3, w = (a + 2) % 3;
      if (!hi) std::swap(u, w);
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[a] = hi ? k : 0;
            p[u] = i + di;
            p[w] = j + dj;
            return vid(p);
          };
          const int c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
          mesh.add_face(c00, c10, c11);
          mesh.add_face(c00, c11, c01);
        }
    }
  return mesh;
}

Mesh make_hand(int scale) {
  const int s = std::max(1, scale);
  // Layout in voxel units at scale 1: palm x ∈ [2, 13), y ∈ [0, 12), z ∈ [0, 4); fingers 2 × 2 thick with
  // 1-voxel gaps, forward along +y then up along +z; thumb out along −x from the palm's side, then up.
  const int nx = 13 * s, ny = 20 * s, nz = 12 * s;
  std::vector<char> occ(static_cast<size_t>(nx) * ny * nz, 0);
  auto fill = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int z = z0 * s; z < z1 * s; ++z)
      for (int y = y0 * s; y < y1 * s; ++y)
        for (int x = x0 * s; x < x1 * s; ++x) occ[(static_cast<size_t>(z) * ny + y) * nx + x] = 1;
  };
  fill(2, 13, 0, 12, 0, 4);  // palm
  for (int i = 0; i < 4; ++i) {
    const int x0 = 2 + 3 * i, len = i == 0 || i == 3 ? 6 : 8, up = i == 0 || i == 3 ? 7 : 10;
    fill(x0, x0 + 2, 12, 12 + len, 0, 2);                      // forward
    fill(x0, x0 + 2, 12 + len - 2, 12 + len, 2, 2 + up);       // bent up
  }
  fill(0, 2, 3, 5, 0, 2);  // thumb, sideways
  fill(0, 2, 3, 5, 2, 9);  // and up, along the palm's side
  Mesh mesh = make_voxel_surface(nx, ny, nz, occ);
  taubin_smooth(mesh, 10 * s);
  return mesh;
}

Mesh make_genus4_plate(int scale) {
  const int s = std::max(1, scale);
  const int nx = 20 * s, ny = 7 * s, nz = 3 * s;
  std::vector<char> occ(static_cast<size_t>(nx) * ny * nz, 1);
  for (int h = 0; h < 4; ++h)
    for (int z = 0; z < nz; ++z)
      for (int y = 2 * s; y < 5 * s; ++y)
        for (int x = (2 + 4 * h) * s; x < (5 + 4 * h) * s; ++x) occ[(static_cast<size_t>(z) * ny + y) * nx + x] = 0;
  Mesh mesh = make_voxel_surface(nx, ny, nz, occ);
  taubin_smooth(mesh, 10 * s);
  return mesh;
}

}  // namespace flowfold
