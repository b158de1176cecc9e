#pragma once
// Output profiles: how each kind of line, fill and text on a sheet looks. Profiles are data files in
// templates/ (INI-like: [section], key = value, # comments; see templates/print.ini for every key), built
// into the program so it runs from anywhere; a path to a file works too.
#include <string>
#include <vector>

namespace flowfold {

struct Rgba {
  double r = 0, g = 0, b = 0, a = 1;  ///< each in [0, 1]
};

struct LineStyle {
  bool draw = true;
  Rgba color;
  double width = 0.1;         ///< mm
  std::vector<double> dash;   ///< mm, alternating on/off; empty = solid
};

struct FillStyle {
  bool draw = false;
  Rgba color;
};

struct TextStyle {
  bool draw = true;
  Rgba color;
  std::string font;           ///< Pango family; empty = the page font
  /// Drawn around the text where the sheet is textured, so a dark id reads on a dark texture; alpha 0 = none.
  Rgba halo{1, 1, 1, 0};
};

/// Cutting machines and print-and-cut ([cutter] section; see docs/cutters.md).
struct CutterStyle {
  bool plain_svg = false;           ///< svg = plain: a .svg output is the plain cutter SVG (render/cutter_svg.h)
  bool cut_file = false;            ///< cut_file = yes: a .pdf/.png print also writes OUT-cut.svg beside it
  std::string marks = "none";       ///< registration marks printed on the sheets: none or silhouette
  std::vector<double> perforation;  ///< mm on/off of the fold kinds that are perforated
  /// What cutter outputs do along mountain folds, valley folds and tab hinges: "score", "perforate" (dashes of
  /// `perforation`) or "skip". Not given: perforate when `perforation` is given, else score.
  std::string mountain, valley, tab_fold;
  bool group_tools = false;         ///< order = tools: each piece's folds kind by kind (fewer pen changes)
  bool engrave = true;              ///< engrave = yes: piece names and edge ids on the DXF ENGRAVE layer
};

struct Profile {
  std::string name;
  Rgba background{1, 1, 1, 1};  ///< painted on raster output only (PNG); vector pages stay transparent
  std::string font = "DejaVu Sans";
  // [layout]: defaults for the layout options, applied when the user does not give them.
  std::string tabs = "one";
  double tab_width = 5, tab_angle = 45;
  std::string paper;            ///< empty = the command line's default (a4)
  double margin = 0;            ///< mm; 0 = the command line's default (10)
  CutterStyle cutter;
  LineStyle cut, mountain, valley, tab_fold, frame, scale_bar, crop_mark;
  FillStyle tab, face;
  TextStyle edge_id, piece_label, title, note, page_number;
};

/// Parses profile text. `origin` names it in messages. Unknown sections or keys and bad values are errors
/// (a typo must not silently fall back). \throw UsageError
Profile parse_profile(const std::string& text, const std::string& origin);

/// A built-in profile by name ("print", ...) or a profile file by path (anything with a '/' or ending in
/// ".ini"). \throw UsageError for an unknown name or an unreadable or bad file.
Profile load_profile(const std::string& name_or_path);

/// Names of the built-in profiles (the templates/*.ini files the program was built with), sorted.
std::vector<std::string> builtin_profile_names();

}  // namespace flowfold
