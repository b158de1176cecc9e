#include "render/guide.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "layout/labels.h"
#include "mesh/topology.h"

namespace flowfold {

namespace {

// Page geometry of the guide, mm.
constexpr double kHeader = 16;      // title and the line under it
constexpr double kFooterBand = 6;   // page number, as on the sheets
constexpr double kRow = 4.4;        // one line of the list of pieces
constexpr double kListCap = 2.2;
constexpr double kListColumn = 62;  // "AB  page 12  joins AC, AD, AE" at 2.2 mm
constexpr double kListHead = 8;     // the list's heading
constexpr double kCard = 46;        // a piece's card (pieces mode), square
constexpr double kCardGap = 2;
constexpr double kPixelsPerMm = 2;  // the depth buffer that finds where each name shows

struct PageFrame {
  Rect printable;
  double avail = 0;  // height between the header and the footer band
  int columns = 1;
};

PageFrame frame_of(const Sheets& sheets) {
  PageFrame f;
  f.printable = sheets.pages.front().printable;
  f.avail = f.printable.height() - kHeader - kFooterBand;
  f.columns = std::max(1, static_cast<int>(f.printable.width() / kListColumn));
  return f;
}

// Height of the four views on the first page: what the list leaves, within 40 % to 72 % of the page.
double views_height(const PageFrame& f, int pieces) {
  const double list = kListHead + std::ceil(pieces / static_cast<double>(f.columns)) * kRow;
  return std::clamp(f.avail - list, 0.4 * f.avail, 0.72 * f.avail);
}

int rows_first(const PageFrame& f, int pieces) {
  // The slack keeps a list sized to fit from losing its last row to rounding.
  return std::max(0, static_cast<int>((f.avail - views_height(f, pieces) - kListHead) / kRow + 1e-6));
}
int rows_other(const PageFrame& f) { return std::max(1, static_cast<int>((f.avail - kListHead) / kRow)); }

int cards_per_page(const PageFrame& f) {
  const int cols = std::max(1, static_cast<int>((f.printable.width() + kCardGap) / (kCard + kCardGap)));
  const int rows = std::max(1, static_cast<int>((f.avail + kCardGap) / (kCard + 4 + kCardGap)));
  return cols * rows;
}

int list_pages(const PageFrame& f, int pieces) {
  const int first = rows_first(f, pieces) * f.columns;
  if (pieces <= first) return 1;
  const int per = rows_other(f) * f.columns;
  return 1 + (pieces - first + per - 1) / per;
}

// A view direction: screen right, screen up, and towards the viewer (right-handed, model units).
struct Camera {
  Vec3 right, up, toward;
};

Camera camera(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * M_PI / 180, el = elevation_deg * M_PI / 180;
  const Vec3 toward(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  const Vec3 right = Vec3::UnitY().cross(toward).normalized();
  return {right, toward.cross(right), toward};
}

const Camera kFront{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
const Camera kSide{-Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};  // seen from the right (+X)
const Camera kTop{Vec3::UnitX(), -Vec3::UnitZ(), Vec3::UnitY()};

// What the views share: the mesh, each face's sheet piece, which edges are seams, whether back faces hide.
struct Model {
  const Mesh* mesh = nullptr;
  std::vector<int> piece_of_face;
  std::vector<std::array<bool, 3>> seam;
  bool closed = true;
};

Model model_of(const Mesh& mesh, const Sheets& sheets, const Topology& topo) {
  Model m;
  m.mesh = &mesh;
  m.piece_of_face.assign(mesh.num_faces(), -1);
  for (const Page& page : sheets.pages)
    for (size_t i = 0; i < page.face_mesh.size() && i < page.face_piece.size(); ++i) {
      const int f = page.face_mesh[i];
      if (f >= 0 && f < mesh.num_faces()) m.piece_of_face[f] = page.face_piece[i];
    }
  m.seam.assign(mesh.num_faces(), {false, false, false});
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor[f][k];
      if (g < 0) m.closed = false;
      m.seam[f][k] = g < 0 || m.piece_of_face[g] != m.piece_of_face[f];
    }
  for (const Edge& e : topo.edges)
    if (e.sides.size() != 2) m.closed = false;
  return m;
}

// One face projected: screen position (model units, y up), depth (larger is nearer), facing.
struct Projected {
  std::array<Vec2, 3> p;
  double depth = 0;
  double facing = 0;  // unit normal · toward
  int face = 0;
};

std::vector<Projected> project(const Model& m, const Camera& c) {
  const Mesh& mesh = *m.mesh;
  std::vector<Projected> out;
  out.reserve(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Projected pr;
    pr.face = f;
    Vec3 sum(0, 0, 0);
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = mesh.corner(f, k);
      pr.p[k] = Vec2(v.dot(c.right), v.dot(c.up));
      sum += v;
    }
    const Vec3 n = face_area_vector(mesh.positions, mesh.faces[f]);
    const double len = n.norm();
    if (!(len > 0)) continue;
    pr.facing = n.dot(c.toward) / len;
    // A face seen edge-on covers nothing; a back face of a closed model is always behind a front face.
    if (std::abs(pr.facing) < 1e-6 || (m.closed && pr.facing < 0)) continue;
    pr.depth = sum.dot(c.toward) / 3;
    out.push_back(pr);
  }
  // Back to front; ties by face id so the order (and the file) is the same every run.
  std::sort(out.begin(), out.end(), [](const Projected& a, const Projected& b) {
    return a.depth != b.depth ? a.depth < b.depth : a.face < b.face;
  });
  return out;
}

struct Extent {
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  void add(const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  Vec2 size() const { return lo.x() > hi.x() ? Vec2(0, 0) : Vec2(hi - lo); }
};

Extent extent_of(const Mesh& mesh, const Camera& c) {
  Extent e;
  for (const Vec3& v : mesh.positions) e.add(Vec2(v.dot(c.right), v.dot(c.up)));
  return e;
}

// mm per model unit that fits extent `e` into `box` (less a small inset).
double fit(const Extent& e, const Rect& box) {
  const Vec2 s = e.size();
  const double w = box.width() - 4, h = box.height() - 4;
  double k = INFINITY;
  if (s.x() > 0) k = std::min(k, w / s.x());
  if (s.y() > 0) k = std::min(k, h / s.y());
  return std::isfinite(k) && k > 0 ? k : 1;
}

// Light from the upper left, in front: faces turned to it are lighter (every shade keeps the hue).
double shade(const Vec3& n_view) {
  const Vec3 light = Vec3(-0.45, 0.6, 0.66).normalized();
  return 0.72 + 0.28 * std::max(0.0, n_view.dot(light));
}

// The piece id seen at each pixel of `box` (-1 background), nearest face wins: where names can go.
struct IdBuffer {
  int w = 0, h = 0;
  std::vector<int> id;
  std::vector<double> depth;
};

IdBuffer rasterize(const std::vector<GuideTriangle>& tris, const std::vector<double>& depth, const Rect& box) {
  IdBuffer b;
  b.w = std::max(1, static_cast<int>(box.width() * kPixelsPerMm));
  b.h = std::max(1, static_cast<int>(box.height() * kPixelsPerMm));
  b.id.assign(static_cast<size_t>(b.w) * b.h, -1);
  b.depth.assign(b.id.size(), -INFINITY);
  for (size_t t = 0; t < tris.size(); ++t) {
    std::array<Vec2, 3> q;
    for (int k = 0; k < 3; ++k) q[k] = (tris[t].p[k] - Vec2(box.x0, box.y0)) * kPixelsPerMm;
    const double area = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    if (area == 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()}))));
    const int x1 = std::min(b.w - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()}))));
    const int y1 = std::min(b.h - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 s(x + 0.5, y + 0.5);
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Vec2 a = q[(k + 1) % 3], c = q[(k + 2) % 3];
          w[k] = ((c - a).x() * (s - a).y() - (c - a).y() * (s - a).x()) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        const size_t i = static_cast<size_t>(y) * b.w + x;
        if (depth[t] >= b.depth[i]) b.depth[i] = depth[t], b.id[i] = tris[t].piece;
      }
  }
  return b;
}

// Per pixel the chamfer distance (pixels) to the nearest pixel of another id or the border.
std::vector<double> distance_inside(const IdBuffer& b) {
  std::vector<double> d(b.id.size(), 0);
  auto at = [&](int x, int y) -> double& { return d[static_cast<size_t>(y) * b.w + x]; };
  auto id = [&](int x, int y) { return b.id[static_cast<size_t>(y) * b.w + x]; };
  for (int y = 0; y < b.h; ++y)
    for (int x = 0; x < b.w; ++x) {
      double v = (x == 0 || y == 0) ? 1 : 1e9;
      if (x > 0 && id(x - 1, y) == id(x, y)) v = std::min(v, at(x - 1, y) + 1);
      else if (x > 0) v = 1;
      if (y > 0 && id(x, y - 1) == id(x, y)) v = std::min(v, at(x, y - 1) + 1);
      else if (y > 0) v = 1;
      at(x, y) = v;
    }
  for (int y = b.h - 1; y >= 0; --y)
    for (int x = b.w - 1; x >= 0; --x) {
      double v = at(x, y);
      if (x == b.w - 1 || y == b.h - 1) v = 1;
      if (x + 1 < b.w) v = std::min(v, id(x + 1, y) == id(x, y) ? at(x + 1, y) + 1 : 1.0);
      if (y + 1 < b.h) v = std::min(v, id(x, y + 1) == id(x, y) ? at(x, y + 1) + 1 : 1.0);
      at(x, y) = v;
    }
  return d;
}

// Each piece's name where it shows most (the pixel deepest inside its visible area), sized to fit there.
// `only` >= 0 names only that piece (a card).
std::vector<Label> place_names(const IdBuffer& b, const Rect& box, const std::vector<GuidePiece>& pieces,
                               int only = -1) {
  const std::vector<double> d = distance_inside(b);
  std::vector<double> best(pieces.size(), 0);
  std::vector<size_t> where(pieces.size(), 0);
  for (size_t i = 0; i < b.id.size(); ++i) {
    const int p = b.id[i];
    if (p >= 0 && p < static_cast<int>(pieces.size()) && d[i] > best[p]) best[p] = d[i], where[p] = i;
  }
  std::vector<Label> out;
  for (size_t p = 0; p < pieces.size(); ++p) {
    if (only >= 0 && static_cast<int>(p) != only) continue;
    const double r = best[p] / kPixelsPerMm;  // mm of the piece around the spot
    const double k = estimate_text_width(pieces[p].name, 1.0);
    const double cap = std::min(4.0, 1.8 * r / std::sqrt(1 + k * k));
    if (cap < 1.4) continue;  // too little of it shows here to name it legibly
    const Vec2 c(box.x0 + (where[p] % b.w + 0.5) / kPixelsPerMm, box.y0 + (where[p] / b.w + 0.5) / kPixelsPerMm);
    out.push_back({pieces[p].name, c, 0, cap, 0, LabelKind::Piece});
  }
  return out;
}

// The triangles of one view fitted into `box` at `scale` mm per unit, centred; `depth` out for rasterizing.
std::vector<GuideTriangle> view_triangles(const Model& m, const Camera& c, const Rect& box, double scale,
                                          std::vector<double>& depth) {
  const Extent e = extent_of(*m.mesh, c);
  const Vec2 mid = 0.5 * (e.lo + e.hi);
  const Vec2 centre(0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1));
  std::vector<GuideTriangle> out;
  depth.clear();
  for (const Projected& pr : project(m, c)) {
    GuideTriangle t;
    for (int k = 0; k < 3; ++k) {
      const Vec2 q = (pr.p[k] - mid) * scale;
      t.p[k] = Vec2(centre.x() + q.x(), centre.y() - q.y());  // page y is down
    }
    t.piece = m.piece_of_face[pr.face];
    const Vec3 n = face_area_vector(m.mesh->positions, m.mesh->faces[pr.face]).normalized();
    const Vec3 nv(n.dot(c.right), n.dot(c.up), n.dot(c.toward));
    t.shade = pr.facing >= 0 ? shade(nv) : 0.6 * shade(-nv);  // the inside of an open model, darker
    t.seam = m.seam[pr.face];
    out.push_back(t);
    depth.push_back(pr.depth);
  }
  return out;
}

GuideView make_view(const Model& m, const Camera& c, const std::string& caption, const Rect& box, double scale,
                    const std::vector<GuidePiece>& pieces) {
  GuideView v;
  v.caption = caption;
  v.box = box;
  std::vector<double> depth;
  v.triangles = view_triangles(m, c, box, scale, depth);
  v.names = place_names(rasterize(v.triangles, depth, box), box, pieces);
  return v;
}

std::string list_line(const GuidePiece& p, int pieces) {
  return p.name + "  page " + std::to_string(p.first_page) +
         (!p.neighbours.empty() ? "" : pieces == 1 ? "  (the whole model)" : "  (a part of its own)");
}

Label left(const std::string& text, double x, double baseline, double cap, double max_w, LabelKind kind) {
  const double w = std::min(estimate_text_width(text, cap), max_w);
  return {text, Vec2(x + w / 2, baseline - cap / 2), 0, cap, max_w, kind};
}

void page_number(GuidePage& page, const PageFrame& f, int number, int total) {
  const std::string text = "page " + std::to_string(number) + " of " + std::to_string(total) + ", assembly guide";
  page.labels.push_back({text, Vec2(0.5 * (f.printable.x0 + f.printable.x1), f.printable.y1 - kFooterBand / 2), 0,
                         2.2, f.printable.width(), LabelKind::PageNumber});
}

void header(GuidePage& page, const PageFrame& f, const std::string& title, const std::string& line) {
  const Rect& r = f.printable;
  page.labels.push_back(left(title, r.x0, r.y0 + 5, 4, r.width(), LabelKind::Title));
  page.labels.push_back(left(line, r.x0, r.y0 + 11, 2.2, r.width(), LabelKind::Note));
}

// List entries [from, to) in columns below `top`.
void list_entries(GuidePage& page, const PageFrame& f, const std::vector<GuidePiece>& pieces, int from, int to,
                  double top, int rows) {
  const Rect& r = f.printable;
  page.labels.push_back(left(from == 0 ? "Pieces, the page each is on, and the pieces it is glued to"
                                       : "Pieces (continued)",
                             r.x0, top + 5, 2.6, r.width(), LabelKind::Title));
  const double col_w = r.width() / f.columns;
  for (int i = from; i < to; ++i) {
    const int slot = i - from, col = slot / rows, row = slot % rows;
    const double x = r.x0 + col * col_w, base = top + kListHead + row * kRow + kListCap + 0.6;
    page.swatches.push_back({{x, base - kListCap - 0.4, x + 3.2, base + 0.4}, i});
    const GuidePiece& p = pieces[i];
    std::string text = list_line(p, static_cast<int>(pieces.size()));
    if (!p.neighbours.empty()) {
      text += "  joins ";
      for (size_t k = 0; k < p.neighbours.size(); ++k) text += (k ? ", " : "") + pieces[p.neighbours[k]].name;
    }
    page.labels.push_back(left(text, x + 4.4, base, kListCap, col_w - 5.5, LabelKind::Note));
  }
}

// The eight corners' directions a card may show its piece from: the one where most of it shows.
Camera best_card_camera(const Model& m, int piece) {
  Camera best = camera(35, 25);
  long best_px = -1;
  const Rect box{0, 0, 30, 30};
  for (int e : {25, -25})
    for (int a : {35, 125, 215, 305}) {
      const Camera c = camera(a, e);
      std::vector<double> depth;
      const std::vector<GuideTriangle> tris = view_triangles(m, c, box, fit(extent_of(*m.mesh, c), box), depth);
      const IdBuffer b = rasterize(tris, depth, box);
      const long px = std::count(b.id.begin(), b.id.end(), piece);
      if (px > best_px) best_px = px, best = c;
    }
  return best;
}

GuideView card(const Model& m, int piece, const std::vector<GuidePiece>& pieces, const Rect& box) {
  const Camera c = best_card_camera(m, piece);
  GuideView v;
  const GuidePiece& p = pieces[piece];
  v.caption = p.name + ", page " + std::to_string(p.first_page);
  v.box = box;
  std::vector<double> depth;
  v.triangles = view_triangles(m, c, box, fit(extent_of(*m.mesh, c), box), depth);
  const auto& nb = p.neighbours;
  for (GuideTriangle& t : v.triangles) {
    t.faded = t.piece != piece;
    t.grey = t.faded && !std::binary_search(nb.begin(), nb.end(), t.piece);
  }
  const IdBuffer ids = rasterize(v.triangles, depth, box);
  v.names = place_names(ids, box, pieces);
  // A ring around the pixels where the piece shows: a small piece is otherwise lost in the grey.
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (size_t i = 0; i < ids.id.size(); ++i)
    if (ids.id[i] == piece) {
      const Vec2 q((i % ids.w + 0.5) / kPixelsPerMm, (i / ids.w + 0.5) / kPixelsPerMm);
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    }
  if (lo.x() <= hi.x() && (hi - lo).norm() > 0.4 * box.width()) {
    // Large enough to see: no ring.
  } else if (lo.x() <= hi.x()) {
    v.ring_center = Vec2(box.x0, box.y0) + 0.5 * (lo + hi);
    v.ring_radius = std::max(3.0, 0.5 * (hi - lo).norm() + 1.5);
  } else {
    v.caption += " (hidden from every side)";
  }
  // On a card the piece's own name is the point; its neighbours' names help too, others would be clutter.
  std::erase_if(v.names, [&](const Label& l) {
    for (size_t q = 0; q < pieces.size(); ++q)
      if (pieces[q].name == l.text)
        return static_cast<int>(q) != piece && !std::binary_search(nb.begin(), nb.end(), static_cast<int>(q));
    return true;
  });
  return v;
}

}  // namespace

GuideMode parse_guide_mode(const std::string& text) {
  if (text == "none") return GuideMode::None;
  if (text == "page") return GuideMode::Page;
  if (text == "pieces") return GuideMode::Pieces;
  throw UsageError("--guide must be none, page or pieces, got '" + text + "'");
}

Rgba guide_color(int index) {
  // HSL with hue stepped by the golden angle; lightness 0.80 / 0.87 alternating, saturation 0.75. Channels are
  // rounded to 8 bits so the colour is the same in every output format (and findable in an SVG).
  const double h = std::fmod(index * 137.50776405, 360.0) / 60.0;
  const double l = index % 2 ? 0.87 : 0.80, s = 0.75;
  const double c = (1 - std::abs(2 * l - 1)) * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = l - c / 2;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  auto q = [](double v) { return std::round(std::clamp(v, 0.0, 1.0) * 255) / 255; };
  return {q(r + m), q(g + m), q(b + m), 1};
}

int guide_page_count(const Sheets& sheets, GuideMode mode) {
  if (mode == GuideMode::None || sheets.pages.empty() || sheets.pieces.empty()) return 0;
  const PageFrame f = frame_of(sheets);
  const int n = static_cast<int>(sheets.pieces.size());
  int pages = list_pages(f, n);
  if (mode == GuideMode::Pieces) pages += (n + cards_per_page(f) - 1) / cards_per_page(f);
  return pages;
}

void renumber_pages(Sheets& sheets, int total) {
  for (Page& page : sheets.pages)
    for (Label& l : page.labels) {
      if (l.kind != LabelKind::PageNumber || l.text.rfind("page ", 0) != 0) continue;
      const size_t of = l.text.find(" of ");
      if (of == std::string::npos) continue;
      size_t end = of + 4;
      while (end < l.text.size() && std::isdigit(static_cast<unsigned char>(l.text[end]))) ++end;
      l.text = l.text.substr(0, of + 4) + std::to_string(total) + l.text.substr(end);
    }
}

AssemblyGuide build_guide(const Mesh& mesh, const Sheets& sheets, GuideMode mode, int first_page, int total_pages) {
  AssemblyGuide g;
  if (sheets.pages.empty()) return g;
  g.width = sheets.pages.front().width;
  g.height = sheets.pages.front().height;
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const Model m = model_of(mesh, sheets, topo);
  const int n = static_cast<int>(sheets.pieces.size());
  g.pieces.resize(n);
  for (int i = 0; i < n; ++i) {
    g.pieces[i].name = sheets.pieces[i].name;
    g.pieces[i].color = guide_color(i);
    g.pieces[i].first_page = sheets.pieces[i].pages.empty() ? 0 : sheets.pieces[i].pages.front() + 1;
  }
  for (const Edge& e : topo.edges)
    for (size_t a = 0; a < e.sides.size(); ++a)
      for (size_t b = a + 1; b < e.sides.size(); ++b) {
        const int p = m.piece_of_face[e.sides[a][0]], q = m.piece_of_face[e.sides[b][0]];
        if (p < 0 || q < 0 || p == q) continue;
        g.pieces[p].neighbours.push_back(q);
        g.pieces[q].neighbours.push_back(p);
      }
  for (GuidePiece& p : g.pieces) {
    std::sort(p.neighbours.begin(), p.neighbours.end());
    p.neighbours.erase(std::unique(p.neighbours.begin(), p.neighbours.end()), p.neighbours.end());
  }
  if (mode == GuideMode::None || n == 0) return g;

  const PageFrame f = frame_of(sheets);
  const Rect& r = f.printable;
  const std::string title = "Assembly guide" + (sheets.title.empty() ? std::string() : ": " + sheets.title);
  const std::string line = (n == 1 ? std::string("1 piece, in the colour of the tag behind its name on the sheets")
                                    : std::to_string(n) + " pieces, each in the colour of the tag behind its name on "
                                                          "the sheets") +
                           "; glue each numbered edge to the edge with the same number";
  int number = first_page;
  // Page 1: the four views in a 2 × 2 grid, the list below.
  GuidePage first;
  header(first, f, title, line);
  const double top = r.y0 + kHeader, vh = views_height(f, n);
  const double cw = r.width() / 2, ch = vh / 2, cap = 4;  // a caption line above each view
  auto cell = [&](int col, int row) {
    return Rect{r.x0 + col * cw + 1, top + row * ch + cap, r.x0 + (col + 1) * cw - 1, top + (row + 1) * ch - 1};
  };
  // Front, side and top at one scale (their sizes compare); the oblique view fitted on its own.
  const Rect c00 = cell(0, 0);
  const double ortho = std::min({fit(extent_of(mesh, kFront), c00), fit(extent_of(mesh, kSide), c00),
                                 fit(extent_of(mesh, kTop), c00)});
  const Camera oblique = camera(35, 25);
  first.views.push_back(make_view(m, kFront, "front", cell(0, 0), ortho, g.pieces));
  first.views.push_back(make_view(m, kSide, "side (from the right)", cell(1, 0), ortho, g.pieces));
  first.views.push_back(make_view(m, kTop, "top (front down)", cell(0, 1), ortho, g.pieces));
  first.views.push_back(make_view(m, oblique, "oblique (front right, from above)", cell(1, 1),
                                  fit(extent_of(mesh, oblique), cell(1, 1)), g.pieces));
  const int rows1 = rows_first(f, n);
  const int on_first = std::min(n, rows1 * f.columns);
  list_entries(first, f, g.pieces, 0, on_first, top + vh, std::max(1, rows1));
  g.pages.push_back(std::move(first));
  // The rest of the list, when there are more pieces than the first page holds.
  for (int from = on_first; from < n;) {
    GuidePage page;
    header(page, f, title + " (continued)", line);
    const int rows = rows_other(f);
    const int to = std::min(n, from + rows * f.columns);
    list_entries(page, f, g.pieces, from, to, r.y0 + kHeader, rows);
    g.pages.push_back(std::move(page));
    from = to;
  }
  if (mode == GuideMode::Pieces) {
    const int per = cards_per_page(f);
    const int cols = std::max(1, static_cast<int>((r.width() + kCardGap) / (kCard + kCardGap)));
    for (int from = 0; from < n; from += per) {
      GuidePage page;
      header(page, f, title + ": where each piece goes",
             "each piece in its colour, the pieces it is glued to in theirs, the rest grey");
      for (int i = from; i < std::min(n, from + per); ++i) {
        const int slot = i - from, col = slot % cols, row = slot / cols;
        const double x = r.x0 + col * (kCard + kCardGap), y = r.y0 + kHeader + row * (kCard + 4 + kCardGap) + 4;
        GuideView v = card(m, i, g.pieces, Rect{x, y, x + kCard, y + kCard});
        std::string joins;
        for (size_t k = 0; k < g.pieces[i].neighbours.size(); ++k)
          joins += (k ? ", " : "joins ") + g.pieces[g.pieces[i].neighbours[k]].name;
        if (!joins.empty()) v.caption += ", " + joins;
        page.views.push_back(std::move(v));
      }
      g.pages.push_back(std::move(page));
    }
  }
  for (GuidePage& page : g.pages) page_number(page, f, number++, total_pages);
  return g;
}

}  // namespace flowfold
