#include "render/render.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include "core/reproducible_date.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_extension.h"
#include "render/guide_draw.h"
#include "render/text_shaping.h"
#include "render/registration.h"
#include "render/texture.h"

namespace flowfold {

namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;

/// Shapes and caches label texts: Pango layouts at a fixed size, hinting off, so scaling is exact.
class TextCache {
 public:
  TextCache(cairo_t* cr, const std::string& family) {
    context_ = pango_cairo_create_context(cr);
    set_unhinted_font_options(context_, true);
    family_ = family;
  }
  ~TextCache() {
    for (auto& [key, t] : cache_) g_object_unref(t.layout);
    g_object_unref(context_);
  }
  TextCache(const TextCache&) = delete;
  TextCache& operator=(const TextCache&) = delete;

  struct Shaped {
    PangoLayout* layout;
    double width;     ///< logical width, mm at kShapeEm
    double baseline;  ///< from the layout's top, mm at kShapeEm
    /// When the text is one run in one font (ids, names): its glyphs, drawn directly (several times faster
    /// than the whole layout); else null and the layout is drawn.
    PangoFont* font = nullptr;
    PangoGlyphString* glyphs = nullptr;
  };
  const Shaped& get(const std::string& text, const std::string& family) {
    const std::string fam = family.empty() ? family_ : family;
    const std::string key = fam + '\n' + text;
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const ShapedText shaped = shape_text(context_, fam, text);
    PangoLayout* layout = shaped.layout;
    Shaped s{layout, shaped.width, shaped.baseline};
    if (pango_layout_get_line_count(layout) == 1) {
      PangoLayoutLine* line = pango_layout_get_line_readonly(layout, 0);
      if (line->runs && !line->runs->next) {
        auto* run = static_cast<PangoGlyphItem*>(line->runs->data);
        s.font = run->item->analysis.font;
        s.glyphs = run->glyphs;
      }
    }
    return cache_.emplace(key, s).first->second;
  }

 private:
  PangoContext* context_;
  std::string family_;
  std::unordered_map<std::string, Shaped> cache_;
};

void set_color(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_line(cairo_t* cr, const LineStyle& s) {
  set_color(cr, s.color);
  cairo_set_line_width(cr, s.width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()), 0);
}

void stroke_segments(cairo_t* cr, const std::vector<const Segment*>& segs, const LineStyle& style) {
  if (!style.draw || segs.empty()) return;
  set_line(cr, style);
  for (const Segment* s : segs) {
    cairo_move_to(cr, s->a.x(), s->a.y());
    cairo_line_to(cr, s->b.x(), s->b.y());
  }
  cairo_stroke(cr);
}

const TextStyle& text_style(const Profile& p, LabelKind kind) {
  switch (kind) {
    case LabelKind::EdgeId: return p.edge_id;
    case LabelKind::Piece: return p.piece_label;
    case LabelKind::Title: return p.title;
    case LabelKind::PageNumber: return p.page_number;
    case LabelKind::Note: break;
  }
  return p.note;
}

/// Draws label `l` filled; or, with `halo_mm` > 0, only a stroke that far around its glyphs (in the current
/// source colour), to lay under the filled text.
void draw_label(cairo_t* cr, TextCache& cache, const Label& l, const TextStyle& style, double halo_mm = 0) {
  const TextCache::Shaped& s = cache.get(l.text, style.font);
  if (s.width <= 0) return;
  double k = l.height / (kShapeEm * kCapHeightEm);  // layout mm → label mm
  if (l.max_width > 0 && s.width * k > l.max_width) k = l.max_width / s.width;
  cairo_save(cr);
  cairo_translate(cr, l.center.x(), l.center.y());
  cairo_rotate(cr, l.angle_rad);
  cairo_scale(cr, k, k);
  // Centre the cap box (baseline up to cap height) on the label's centre.
  if (s.glyphs) {
    cairo_move_to(cr, -s.width / 2, kShapeEm * kCapHeightEm / 2);  // glyphs are drawn on the baseline
    if (halo_mm > 0) pango_cairo_glyph_string_path(cr, s.font, s.glyphs);
    else pango_cairo_show_glyph_string(cr, s.font, s.glyphs);
  } else {
    cairo_move_to(cr, -s.width / 2, -(s.baseline - kShapeEm * kCapHeightEm / 2));
    if (halo_mm > 0) pango_cairo_layout_path(cr, s.layout);
    else pango_cairo_show_layout(cr, s.layout);
  }
  if (halo_mm > 0) {
    cairo_set_line_width(cr, 2 * halo_mm / k);  // a stroke straddles the outline
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

/// Draws one page in mm (the caller has set the transform). Model ink is clipped to the page's content
/// area, decorations to its printable area: nothing reaches the margins.
/// Where face `t.glued_to` lies when unfolded across the tab's base (so its texture continues onto the tab):
/// its corners in mesh.faces order, page mm. False when the tab does not say.
bool glued_face_corners(const Mesh& mesh, const Tab& t, std::array<Vec2, 3>& out) {
  const int f = t.face, g = t.glued_to;
  if (f < 0 || g < 0 || f >= mesh.num_faces() || g >= mesh.num_faces() || t.polygon.size() < 3) return false;
  const int va = mesh.faces[f][t.corner], vb = mesh.faces[f][(t.corner + 1) % 3];
  int ia = -1, ib = -1, ic = -1;
  for (int k = 0; k < 3; ++k) (mesh.faces[g][k] == va ? ia : mesh.faces[g][k] == vb ? ib : ic) = k;
  if (ia < 0 || ib < 0 || ic < 0) return false;
  const Vec3 A = mesh.positions[va], B = mesh.positions[vb], C = mesh.positions[mesh.faces[g][ic]];
  // The mesh edge under the tab (its base may be only part of it).
  const bool edge_given = (t.edge.b - t.edge.a).norm() > 0;
  const Vec2 a = edge_given ? t.edge.a : t.polygon[0], b = edge_given ? t.edge.b : t.polygon[1];
  const double len3 = (B - A).norm(), len2 = (b - a).norm();
  if (len3 <= 0 || len2 <= 0) return false;
  const double s = len2 / len3;
  const Vec3 e = (B - A) / len3;
  const double along = (C - A).dot(e), across = (C - A - along * e).norm();
  const Vec2 u = (b - a) / len2;
  Vec2 n(-u.y(), u.x());
  Vec2 centroid(0, 0);
  for (const Vec2& p : t.polygon) centroid += p / static_cast<double>(t.polygon.size());
  if (n.dot(centroid - a) < 0) n = -n;  // the tab's side of its base
  out[ia] = a;
  out[ib] = b;
  out[ic] = a + u * (along * s) + n * (across * s);
  return true;
}

// The guide colour of each piece name (empty without a guide).
using NameTags = std::unordered_map<std::string, Rgba>;

NameTags name_tags(const AssemblyGuide* guide) {
  NameTags tags;
  if (guide)
    for (const GuidePiece& p : guide->pieces) tags.emplace(p.name, p.color);
  return tags;
}

void draw_page(cairo_t* cr, const Page& page, const Profile& prof, TextCache& text, const TexturePainter* painter,
               bool tab_texture, const NameTags& tags) {
  cairo_save(cr);
  cairo_rectangle(cr, page.printable.x0, page.printable.y0, page.printable.width(), page.printable.height());
  cairo_clip(cr);
  cairo_save(cr);
  cairo_rectangle(cr, page.content.x0, page.content.y0, page.content.width(), page.content.height());
  cairo_clip(cr);
  if (prof.face.draw && !page.faces.empty()) {
    set_color(cr, prof.face.color);
    for (const auto& t : page.faces) {
      cairo_move_to(cr, t[0].x(), t[0].y());
      cairo_line_to(cr, t[1].x(), t[1].y());
      cairo_line_to(cr, t[2].x(), t[2].y());
      cairo_close_path(cr);
    }
    cairo_fill(cr);
  }
  if (painter)
    for (size_t i = 0; i < page.faces.size() && i < page.face_mesh.size(); ++i)
      painter->paint_face(cr, page.face_mesh[i], page.faces[i]);
  if (prof.tab.draw && !page.tabs.empty()) {
    set_color(cr, prof.tab.color);
    for (const Tab& t : page.tabs) {
      for (size_t i = 0; i < t.polygon.size(); ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, t.polygon[i].x(), t.polygon[i].y());
      cairo_close_path(cr);
    }
    cairo_fill(cr);
  }
  if (painter && tab_texture) {
    std::array<Vec2, 3> corners;
    for (const Tab& t : page.tabs)
      if (painter->paints(t.glued_to) && glued_face_corners(painter->mesh(), t, corners))
        painter->paint_polygon(cr, t.glued_to, corners, t.polygon);
  }
  // Halos under the lines too: an id printed over a line leaves the line whole. Only where there is a texture
  // to read the ids against.
  if (painter)
    for (const Label& l : page.labels) {
      const TextStyle& style = text_style(prof, l.kind);
      if ((l.kind == LabelKind::EdgeId || l.kind == LabelKind::Piece) && style.draw && style.halo.a > 0) {
        set_color(cr, style.halo);
        draw_label(cr, text, l, style, kHaloPerCapHeight * l.height);
      }
    }
  // Under the lines, so no fold or cut is hidden by a tag.
  for (const Label& l : page.labels)
    if (l.kind == LabelKind::Piece)
      if (const auto it = tags.find(l.text); it != tags.end()) draw_name_tag(cr, l, it->second);
  std::vector<const Segment*> mountain, valley, tab_fold, cuts;
  for (const FoldLine& f : page.folds)
    (f.kind == FoldKind::Mountain ? mountain : f.kind == FoldKind::Valley ? valley : tab_fold).push_back(&f.line);
  for (const Segment& s : page.cuts) cuts.push_back(&s);
  std::vector<const Segment*> leaders;
  for (const Segment& s : page.leaders) leaders.push_back(&s);
  stroke_segments(cr, leaders, prof.crop_mark);  // thin, like a crop mark: it points, it is not cut
  stroke_segments(cr, tab_fold, prof.tab_fold);
  stroke_segments(cr, valley, prof.valley);
  stroke_segments(cr, mountain, prof.mountain);
  stroke_segments(cr, cuts, prof.cut);
  for (const Label& l : page.labels)
    if ((l.kind == LabelKind::EdgeId || l.kind == LabelKind::Piece) && text_style(prof, l.kind).draw) {
      set_color(cr, text_style(prof, l.kind).color);
      draw_label(cr, text, l, text_style(prof, l.kind));
    }
  cairo_restore(cr);

  // Decorations: title block, legend swatches, scale bar, crop marks, page numbers.
  for (MarkKind kind : {MarkKind::Frame, MarkKind::ScaleBar, MarkKind::CropMark, MarkKind::LegendCut,
                        MarkKind::LegendMountain, MarkKind::LegendValley, MarkKind::LegendTab}) {
    const LineStyle& style = kind == MarkKind::Frame        ? prof.frame
                             : kind == MarkKind::ScaleBar   ? prof.scale_bar
                             : kind == MarkKind::CropMark   ? prof.crop_mark
                             : kind == MarkKind::LegendCut  ? prof.cut
                             : kind == MarkKind::LegendMountain ? prof.mountain
                             : kind == MarkKind::LegendValley   ? prof.valley
                                                                : prof.tab_fold;
    std::vector<const Segment*> segs;
    for (const Mark& m : page.marks)
      if (m.kind == kind) segs.push_back(&m.line);
    stroke_segments(cr, segs, style);
  }
  for (const Label& l : page.labels)
    if (l.kind != LabelKind::EdgeId && l.kind != LabelKind::Piece && text_style(prof, l.kind).draw) {
      set_color(cr, text_style(prof, l.kind).color);
      draw_label(cr, text, l, text_style(prof, l.kind));
    }
  cairo_restore(cr);
  // Print-and-cut registration marks sit in the margins, outside the printable clip.
  if (prof.cutter.marks == "silhouette") {
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (const Rect& r : silhouette_type1_marks(page.width, page.height).filled)
      cairo_rectangle(cr, r.x0, r.y0, r.width(), r.height());
    cairo_fill(cr);
  }
}

void check_status(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS) throw OutputError(path, std::string("cannot draw: ") + cairo_status_to_string(status));
}


void render_pdf(const Sheets& sheets, const Profile& prof, const std::string& path, const RenderOptions& opt,
                const TexturePainter* painter) {
  write_atomically(path, [&](const std::string& tmp) {
    const Page& first = sheets.pages.front();
    cairo_surface_t* surface = cairo_pdf_surface_create(tmp.c_str(), first.width * kPointsPerMm, first.height * kPointsPerMm);
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> guard(surface, cairo_surface_destroy);
    check_status(cairo_surface_status(surface), path);
    const std::string title = sheets.title.empty() ? "flowfold sheets" : sheets.title;
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, opt.creator.c_str());
    const std::string date = reproducible_date();
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
    cairo_t* cr = cairo_create(surface);
    {
      TextCache text(cr, prof.font);
      const NameTags tags = name_tags(opt.guide);
      for (const Page& page : sheets.pages) {
        cairo_pdf_surface_set_size(surface, page.width * kPointsPerMm, page.height * kPointsPerMm);
        cairo_save(cr);
        cairo_scale(cr, kPointsPerMm, kPointsPerMm);
        draw_page(cr, page, prof, text, painter, opt.tab_texture, tags);
        cairo_restore(cr);
        cairo_show_page(cr);
      }
      if (opt.guide)
        for (const GuidePage& page : opt.guide->pages) {
          cairo_pdf_surface_set_size(surface, opt.guide->width * kPointsPerMm, opt.guide->height * kPointsPerMm);
          cairo_save(cr);
          cairo_scale(cr, kPointsPerMm, kPointsPerMm);
          draw_guide_page(cr, *opt.guide, page, prof);
          cairo_restore(cr);
          cairo_show_page(cr);
        }
    }
    const cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    check_status(status, path);
    check_status(cairo_surface_status(surface), path);
  });
}

// What one page file shows: its size in mm and how it is drawn (a sheet or a guide page), in mm.
struct PageDrawing {
  double width = 0, height = 0;
  std::function<void(cairo_t*, TextCache&)> draw;
};

PageDrawing page_drawing(const Sheets& sheets, int i, const Profile& prof, const RenderOptions& opt,
                         const TexturePainter* painter, const NameTags& tags) {
  const int n = static_cast<int>(sheets.pages.size());
  if (i < n) {
    const Page& page = sheets.pages[i];
    return {page.width, page.height, [&page, &prof, &opt, painter, &tags](cairo_t* cr, TextCache& text) {
              draw_page(cr, page, prof, text, painter, opt.tab_texture, tags);
            }};
  }
  const AssemblyGuide& g = *opt.guide;
  const GuidePage& page = g.pages[i - n];
  return {g.width, g.height, [&g, &page, &prof](cairo_t* cr, TextCache&) { draw_guide_page(cr, g, page, prof); }};
}

void render_svg_page(const PageDrawing& page, const Profile& prof, const std::string& path, const std::string& tmp) {
  // With the document unit set to mm, Cairo writes width="210mm" and a viewBox in the same numbers, so
  // user units are millimetres.
  cairo_surface_t* surface = cairo_svg_surface_create(tmp.c_str(), page.width, page.height);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> guard(surface, cairo_surface_destroy);
  check_status(cairo_surface_status(surface), path);
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_MM);
  cairo_t* cr = cairo_create(surface);
  {
    TextCache text(cr, prof.font);
    page.draw(cr, text);
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  check_status(status, path);
  check_status(cairo_surface_status(surface), path);
}

void render_png_page(const PageDrawing& page, const Profile& prof, const std::string& path, const std::string& tmp,
                     double dpi) {
  const double px_per_mm = dpi / 25.4;
  const int w = std::max(1, static_cast<int>(std::lround(page.width * px_per_mm)));
  const int h = std::max(1, static_cast<int>(std::lround(page.height * px_per_mm)));
  if (static_cast<double>(w) * h > 400e6) throw UsageError("--dpi too high for this page size (over 400 megapixels)");
  // A see-through background (print-then-cut images) needs an alpha channel.
  cairo_surface_t* surface =
      cairo_image_surface_create(prof.background.a < 1 ? CAIRO_FORMAT_ARGB32 : CAIRO_FORMAT_RGB24, w, h);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> guard(surface, cairo_surface_destroy);
  check_status(cairo_surface_status(surface), path);
  cairo_t* cr = cairo_create(surface);
  set_color(cr, prof.background);
  cairo_paint(cr);
  {
    cairo_scale(cr, px_per_mm, px_per_mm);
    TextCache text(cr, prof.font);
    page.draw(cr, text);
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  check_status(status, path);
  cairo_surface_flush(surface);
  check_status(cairo_surface_write_to_png(surface, tmp.c_str()), path);
}

}  // namespace

OutputFormat output_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".pdf") return OutputFormat::Pdf;
  if (ext == ".svg") return OutputFormat::Svg;
  if (ext == ".png") return OutputFormat::Png;
  throw UsageError("cannot tell the output format of '" + path + "': use a .pdf, .svg or .png file name");
}

std::vector<std::string> page_file_names(const std::string& path, int pages) {
  if (pages <= 1) return {path};
  const std::filesystem::path p(path);
  std::vector<std::string> names;
  for (int i = 1; i <= pages; ++i)
    names.push_back((p.parent_path() / (p.stem().string() + "-" + std::to_string(i) + p.extension().string())).string());
  return names;
}

namespace {

// Whether `file` starts as the pages flowfold writes in the format of `extension` do.
bool looks_like_our_page(const std::string& file, const std::string& extension) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(file, ec))) return false;
  char head[16] = {};
  FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return false;
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  const std::string start(head, n);
  if (extension == ".svg") return start.rfind("<?xml", 0) == 0 || start.rfind("<svg", 0) == 0;
  if (extension == ".png") return start.rfind("\x89PNG", 0) == 0;
  if (extension == ".dxf") return start.find("SECTION") != std::string::npos;
  if (extension == ".plt") return start.rfind("IN;", 0) == 0;
  return false;
}

void remove_stale_pages(const std::string& path, int pages) {
  const std::string extension = lower_extension(path);
  std::vector<std::string> stale;
  if (pages > 1) stale.push_back(path);
  // The earlier run's pages continue the numbering without a gap; the first missing number ends them.
  for (int k = pages > 1 ? pages + 1 : 1;; ++k) {
    const std::string name = page_file_names(path, k + 1)[k - 1];
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(name, ec))) break;
    stale.push_back(name);
  }
  for (const std::string& name : stale)
    if (looks_like_our_page(name, extension)) std::remove(name.c_str());
}

}  // namespace

std::vector<std::string> write_page_files(const std::string& path, int pages,
                                          const std::function<void(int, const std::string&)>& write) {
  const std::vector<std::string> names = page_file_names(path, pages);
  OutputSet set;
  for (int i = 0; i < pages; ++i) set.add(names[i], [&](const std::string& tmp) { write(i, tmp); });
  set.commit();
  remove_stale_pages(path, pages);
  return names;
}

RenderResult render_sheets(const Sheets& sheets, const Profile& profile, const std::string& path,
                           const RenderOptions& options) {
  const OutputFormat format = output_format(path);
  if (sheets.pages.empty()) throw UsageError("nothing to render: no pages");
  if (!(options.dpi >= 10 && options.dpi <= 1200)) throw UsageError("--dpi must be in [10, 1200]");
  RenderResult result;
  std::unique_ptr<TexturePainter> textures;
  if (options.mesh) {
    textures = std::make_unique<TexturePainter>(*options.mesh, options.limits);
    result.warnings = textures->warnings();
    if (!textures->any()) textures.reset();
  }
  const TexturePainter* painter = textures.get();
  const NameTags tags = name_tags(options.guide);
  const int guide_pages = options.guide ? static_cast<int>(options.guide->pages.size()) : 0;
  const int pages = static_cast<int>(sheets.pages.size()) + guide_pages;
  switch (format) {
    case OutputFormat::Pdf:
      render_pdf(sheets, profile, path, options, painter);
      result.files.push_back(path);
      break;
    case OutputFormat::Svg: {
      const auto names = page_file_names(path, pages);
      result.files = write_page_files(path, pages, [&](int i, const std::string& tmp) {
        render_svg_page(page_drawing(sheets, i, profile, options, painter, tags), profile, names[i], tmp);
      });
      break;
    }
    case OutputFormat::Png: {
      const int n = options.png_all_pages ? pages : 1;
      const auto names = page_file_names(path, n);
      result.files = write_page_files(path, n, [&](int i, const std::string& tmp) {
        render_png_page(page_drawing(sheets, i, profile, options, painter, tags), profile, names[i], tmp, options.dpi);
      });
      break;
    }
  }
  return result;
}

}  // namespace flowfold
