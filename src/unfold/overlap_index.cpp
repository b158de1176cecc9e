#include "unfold/overlap_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace flowfold {

namespace {

// Cell coordinates are clamped so a wild coordinate cannot overflow; far-away faces share border cells.
constexpr double kMaxCell = (1 << 23) - 1;

std::uint64_t pack(std::int64_t ix, std::int64_t iy, int piece) {
  // 24 bits per coordinate (offset into [0, 2^24)) and 15 bits of the piece, bit 63 clear so no key equals
  // kEmpty. Pieces 32 768 apart share keys: only a cost, since queries compare faces of one piece.
  constexpr std::int64_t kOffset = std::int64_t{1} << 23;
  return (static_cast<std::uint64_t>(piece & 0x7FFF) << 48) | (static_cast<std::uint64_t>(ix + kOffset) << 24) |
         static_cast<std::uint64_t>(iy + kOffset);
}
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
constexpr std::uint64_t kEmpty = ~0ULL;

}  // namespace

OverlapIndex::Box OverlapIndex::box_of(const Corners2& c) {
  Box b;
  b.x0 = std::min({c[0].x(), c[1].x(), c[2].x()});
  b.x1 = std::max({c[0].x(), c[1].x(), c[2].x()});
  b.y0 = std::min({c[0].y(), c[1].y(), c[2].y()});
  b.y1 = std::max({c[0].y(), c[1].y(), c[2].y()});
  return b;
}

OverlapIndex::StoredBox OverlapIndex::stored_box(const Box& b) {
  auto down = [](double x) {
    float f = static_cast<float>(x);
    return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  };
  auto up = [](double x) {
    float f = static_cast<float>(x);
    return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  return {down(b.x0), down(b.y0), up(b.x1), up(b.y1)};
}

OverlapIndex::CellRange OverlapIndex::cells_of(const Box& b) const {
  auto cell_coord = [&](double x) {
    const double c = std::floor(x * inv_cell_);
    return static_cast<std::int64_t>(std::clamp(c, -kMaxCell, kMaxCell));
  };
  return {cell_coord(b.x0), cell_coord(b.y0), cell_coord(b.x1), cell_coord(b.y1)};
}

const OverlapIndex::Cell* OverlapIndex::find_hashed_cell(std::int64_t ix, std::int64_t iy, int piece) const {
  const std::uint64_t key = pack(ix, iy, piece);
  const size_t m = keys_.size() - 1;
  for (size_t i = mix(key) & m;; i = (i + 1) & m) {
    if (keys_[i] == key) return &cells_[slots_[i]];
    if (keys_[i] == kEmpty) return nullptr;
  }
}

void OverlapIndex::make_dense_window(const std::vector<int>& faces) {
  if (faces.empty()) return;
  // The largest piece among `faces` (the lowest id on a tie) gets the window.
  std::vector<int> size;
  for (int f : faces) {
    if (piece_[f] < 0) continue;
    if (piece_[f] >= static_cast<int>(size.size())) size.resize(piece_[f] + 1, 0);
    ++size[piece_[f]];
  }
  if (size.empty()) return;
  dense_piece_ = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  Box all = box_of(corners_[faces[0]]);
  bool first = true;
  for (int f : faces) {
    if (piece_[f] != dense_piece_) continue;
    if (first) all = box_of(corners_[f]), first = false;
    const Box b = box_of(corners_[f]);
    all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
  }
  const CellRange r = cells_of(all);
  const std::int64_t mx = std::max<std::int64_t>(16, (r.ix1 - r.ix0) / 4), my = std::max<std::int64_t>(16, (r.iy1 - r.iy0) / 4);
  const std::int64_t w = r.ix1 - r.ix0 + 1 + 2 * mx, h = r.iy1 - r.iy0 + 1 + 2 * my;
  constexpr std::int64_t kMaxDenseCells = std::int64_t{1} << 22;  // 16 MB of slots at most
  if (w <= 0 || h <= 0 || w > kMaxDenseCells / h) return;
  dense_x0_ = r.ix0 - mx;
  dense_y0_ = r.iy0 - my;
  dense_w_ = w;
  dense_h_ = h;
  dense_.assign(static_cast<size_t>(w * h), -1);
}

OverlapIndex::Cell& OverlapIndex::cell(std::int64_t ix, std::int64_t iy, int piece) {
  const std::int64_t dx = ix - dense_x0_, dy = iy - dense_y0_;
  if (piece == dense_piece_ && dx >= 0 && dy >= 0 && dx < dense_w_ && dy < dense_h_) {
    int& slot = dense_[static_cast<size_t>(dy * dense_w_ + dx)];
    if (slot < 0) {
      slot = static_cast<int>(cells_.size());
      cells_.emplace_back();
    }
    return cells_[slot];
  }
  if (2 * (hashed_cells_ + 1) > keys_.size()) {  // grow: keep the table at most half full
    std::vector<std::uint64_t> old_keys(keys_.size() * 2, kEmpty);
    std::vector<int> old_slots(keys_.size() * 2, -1);
    old_keys.swap(keys_);
    old_slots.swap(slots_);
    const size_t m = keys_.size() - 1;
    for (size_t j = 0; j < old_keys.size(); ++j) {
      if (old_keys[j] == kEmpty) continue;
      size_t i = mix(old_keys[j]) & m;
      while (keys_[i] != kEmpty) i = (i + 1) & m;
      keys_[i] = old_keys[j];
      slots_[i] = old_slots[j];
    }
  }
  const std::uint64_t key = pack(ix, iy, piece);
  const size_t m = keys_.size() - 1;
  size_t i = mix(key) & m;
  for (; keys_[i] != kEmpty; i = (i + 1) & m)
    if (keys_[i] == key) return cells_[slots_[i]];
  keys_[i] = key;
  ++hashed_cells_;
  slots_[i] = static_cast<int>(cells_.size());
  cells_.emplace_back();
  return cells_.back();
}

OverlapIndex::OverlapIndex(const std::vector<int>& faces, const std::vector<Corners2>& corners,
                           const std::vector<int>& piece, double cell_size)
    : piece_(piece), corners_(corners) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) throw std::invalid_argument("OverlapIndex: bad cell size");
  inv_cell_ = 1.0 / cell_size;
  const size_t n = corners.size();
  indexed_.assign(n, 0);
  boxes_.resize(n);
  partners_.resize(n);
  overlapping_pos_.assign(n, -1);
  seen_.assign(n, 0);
  keys_.assign(1024, kEmpty);
  slots_.assign(1024, -1);
  make_dense_window(faces);
  for (int f : faces) {
    indexed_[f] = 1;
    insert(f);
  }
  // Count each pair once: f meets only the faces indexed before it.
  std::vector<char> done(n, 0);
  for (int f : faces) {
    query(box_of(corners_[f]), f, [&](int g) {
      if (!done[g] || piece_[g] != piece_[f]) return;
      if (triangles_overlap(corners_[f], corners_[g])) add_pair(f, g);
    });
    done[f] = 1;
  }
}

void OverlapIndex::insert(int f) {
  boxes_[f] = stored_box(box_of(corners_[f]));
  const CellRange r = cells_of(widen(boxes_[f]));
  for (std::int64_t iy = r.iy0; iy <= r.iy1; ++iy)
    for (std::int64_t ix = r.ix0; ix <= r.ix1; ++ix) cell(ix, iy, piece_[f]).push_back({boxes_[f], f});
}

void OverlapIndex::remove(int f) {
  const CellRange r = cells_of(widen(boxes_[f]));
  for (std::int64_t iy = r.iy0; iy <= r.iy1; ++iy)
    for (std::int64_t ix = r.ix0; ix <= r.ix1; ++ix) {
      Cell& c = cell(ix, iy, piece_[f]);  // exists: f was inserted there
      auto it = std::find_if(c.begin(), c.end(), [f](const CellEntry& e) { return e.face == f; });
      *it = c.back();
      c.pop_back();
    }
}

void OverlapIndex::mark_overlapping(int f) {
  const bool has = !partners_[f].empty();
  const bool listed = overlapping_pos_[f] >= 0;
  if (has && !listed) {
    overlapping_pos_[f] = static_cast<int>(overlapping_.size());
    overlapping_.push_back(f);
  } else if (!has && listed) {
    const int last = overlapping_.back();
    overlapping_[overlapping_pos_[f]] = last;
    overlapping_pos_[last] = overlapping_pos_[f];
    overlapping_.pop_back();
    overlapping_pos_[f] = -1;
  }
}

void OverlapIndex::add_pair(int f, int g) {
  partners_[f].push_back(g);
  partners_[g].push_back(f);
  ++total_;
  mark_overlapping(f);
  mark_overlapping(g);
}

void OverlapIndex::remove_pair(int f, int g) {
  auto drop = [](std::vector<int>& v, int x) {
    auto it = std::find(v.begin(), v.end(), x);
    *it = v.back();
    v.pop_back();
  };
  drop(partners_[f], g);
  drop(partners_[g], f);
  --total_;
  mark_overlapping(f);
  mark_overlapping(g);
}

void OverlapIndex::update(const std::vector<int>& faces, const std::vector<Corners2>& moved) {
  // Drop every pair that involves a moving face, move the faces, then count their pairs again; a pair of
  // two moving faces is counted by the later one of them only.
  std::vector<int> old;
  for (int f : faces) {
    old = partners_[f];
    for (int g : old) remove_pair(f, g);
    remove(f);
  }
  for (size_t i = 0; i < faces.size(); ++i) {
    const int f = faces[i];
    corners_[f] = moved[i];
    indexed_[f] = 2;  // moving, not yet re-counted
  }
  for (int f : faces) insert(f);
  for (int f : faces) {
    query(box_of(corners_[f]), f, [&](int g) {
      if (piece_[g] != piece_[f] || indexed_[g] == 2) return;
      if (triangles_overlap(corners_[f], corners_[g])) add_pair(f, g);
    });
    indexed_[f] = 1;
  }
}

int OverlapIndex::count_at(int f, const Corners2& c) const {
  int n = 0;
  query(box_of(c), f, [&](int g) {
    if (piece_[g] == piece_[f] && triangles_overlap(c, corners_[g])) ++n;
  });
  return n;
}

void OverlapIndex::set_piece(int f, int piece) {
  if (indexed_[f]) throw std::invalid_argument("OverlapIndex::set_piece: face already indexed");
  piece_[f] = piece;
}

void OverlapIndex::add(int f, const Corners2& c) {
  if (indexed_[f]) throw std::invalid_argument("OverlapIndex::add: face already indexed");
  corners_[f] = c;
  query(box_of(c), f, [&](int g) {
    if (piece_[g] == piece_[f] && triangles_overlap(c, corners_[g])) add_pair(f, g);
  });
  indexed_[f] = 1;
  insert(f);
}

int count_overlaps_brute_force(const std::vector<Corners2>& corners, const std::vector<int>& piece) {
  const int n = static_cast<int>(corners.size());
  std::vector<std::array<double, 4>> box(n);
  for (int f = 0; f < n; ++f) {
    const auto& c = corners[f];
    box[f] = {std::min({c[0].x(), c[1].x(), c[2].x()}), std::max({c[0].x(), c[1].x(), c[2].x()}),
              std::min({c[0].y(), c[1].y(), c[2].y()}), std::max({c[0].y(), c[1].y(), c[2].y()})};
  }
  int total = 0;
  for (int f = 0; f < n; ++f) {
    if (piece[f] < 0) continue;
    for (int g = f + 1; g < n; ++g) {
      if (piece[g] != piece[f]) continue;
      if (box[f][0] >= box[g][1] || box[g][0] >= box[f][1] || box[f][2] >= box[g][3] || box[g][2] >= box[f][3])
        continue;
      if (triangles_overlap(corners[f], corners[g])) ++total;
    }
  }
  return total;
}

}  // namespace flowfold
