#include "render/dxf_writer.h"

#include <dxflib/dl_dxf.h>

#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/cutter_order.h"
#include "render/cutter_svg.h"
#include "render/text_outline.h"

namespace flowfold {

namespace {

struct Layer {
  const char* name;
  int color;  // AutoCAD colour index
};
constexpr Layer kEngrave{"ENGRAVE", 7};

Layer layer_of(CutterTool tool) {
  for (const CutterLayer& l : cutter_layers())
    if (l.tool == tool) return {l.dxf_name, l.dxf_color};
  return {"CUT", 1};
}

class PageWriter {
 public:
  PageWriter(DL_Dxf& dxf, DL_WriterA& dw, double page_height) : dxf_(dxf), dw_(dw), height_(page_height) {}

  void polyline(const std::vector<Vec2>& pts, bool closed, const Layer& layer) {
    if (pts.size() < 2) return;
    const DL_Attributes attr(layer.name, 256, 0, "BYLAYER", 1.0);  // colour and line type by layer
    dxf_.writePolyline(dw_, DL_PolylineData(static_cast<int>(pts.size()), 0, 0, closed ? 1 : 0), attr);
    for (const Vec2& p : pts) dxf_.writeVertex(dw_, DL_VertexData(p.x(), height_ - p.y(), 0, 0));
    dxf_.writePolylineEnd(dw_);
  }

 private:
  DL_Dxf& dxf_;
  DL_WriterA& dw_;
  double height_;
};

void write_tables(DL_Dxf& dxf, DL_WriterA& dw) {
  dw.sectionTables();
  dxf.writeVPort(dw);
  dw.tableLinetypes(3);
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  std::vector<Layer> layers;
  for (const CutterLayer& l : cutter_layers()) layers.push_back({l.dxf_name, l.dxf_color});
  layers.push_back(kEngrave);
  dw.tableLayers(static_cast<int>(layers.size()) + 1);
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  for (const Layer& l : layers)
    dxf.writeLayer(dw, DL_LayerData(l.name, 0), DL_Attributes("", l.color, 0, "CONTINUOUS", 1.0));
  dw.tableEnd();
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf.writeDimStyle(dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
  dw.sectionBlocks();
  for (const char* b : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf.writeBlock(dw, DL_BlockData(b, 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, b);
  }
  dw.sectionEnd();
}

/// dxflib writes the OBJECTS section's dictionaries, layouts and variables without their owner (group 330),
/// which strict readers report (ezdxf's audit "fixes" them). Each object referenced from a dictionary entry
/// (350/360) is owned by that dictionary: its 330 goes right after its handle (5), where DXF puts it.
std::string with_object_owners(const std::string& dxf) {
  std::vector<std::pair<std::string, std::string>> pairs;  // (code line as written, value)
  std::istringstream in(dxf);
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) pairs.emplace_back(code, value);
  auto trimmed = [](const std::string& s) {
    const size_t b = s.find_first_not_of(" \r"), e = s.find_last_not_of(" \r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  size_t begin = pairs.size(), end = pairs.size();
  for (size_t i = 0; i + 1 < pairs.size(); ++i)
    if (trimmed(pairs[i].first) == "2" && trimmed(pairs[i].second) == "OBJECTS") begin = i + 1;
    else if (begin < pairs.size() && i > begin && trimmed(pairs[i].first) == "0" && trimmed(pairs[i].second) == "ENDSEC") {
      end = i;
      break;
    }
  if (begin >= end) return dxf;
  std::map<std::string, std::string> owner;
  std::string current;
  for (size_t i = begin; i < end; ++i) {
    const std::string c = trimmed(pairs[i].first);
    if (c == "0") current.clear();
    else if (c == "5" && current.empty()) current = trimmed(pairs[i].second);
    else if ((c == "350" || c == "360") && !current.empty()) owner.emplace(trimmed(pairs[i].second), current);
  }
  std::string out;
  out.reserve(dxf.size() + owner.size() * 16);
  bool in_object = false, has_owner = false;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const std::string c = trimmed(pairs[i].first);
    if (i >= begin && i < end && c == "0") in_object = true, has_owner = false;
    if (c == "330") has_owner = true;
    out += pairs[i].first + "\n" + pairs[i].second + "\n";
    if (in_object && i >= begin && i < end && c == "5" && !has_owner) {
      auto it = owner.find(trimmed(pairs[i].second));
      if (it != owner.end()) out += "330\n" + it->second + "\n";
      in_object = false;
    }
  }
  return out;
}

double write_page(const Page& page, const std::string& file, const DxfOptions& o) {
  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(file.c_str(), DL_Codes::AC1015));
  if (!dw || dw->openFailed()) throw OutputError(file, "cannot open for writing");
  dxf.writeHeader(*dw);
  dw->dxfString(9, "$INSUNITS");
  dw->dxfInt(70, 4);  // millimetres
  dw->dxfString(9, "$MEASUREMENT");
  dw->dxfInt(70, 1);  // metric
  dw->dxfString(9, "$EXTMIN");
  dw->dxfReal(10, 0.0);
  dw->dxfReal(20, 0.0);
  dw->dxfReal(30, 0.0);
  dw->dxfString(9, "$EXTMAX");
  dw->dxfReal(10, page.width);
  dw->dxfReal(20, page.height);
  dw->dxfReal(30, 0.0);
  dw->sectionEnd();
  write_tables(dxf, *dw);

  dw->sectionEntities();
  PageWriter w(dxf, *dw, page.height);
  const CutterPlan plan = plan_cutter_page(page, o.cutter);
  // Engraving first, then the machine order (each piece scored before it is cut free: it may move).
  if (o.cutter.engrave_labels)
    for (const Label& l : page.labels)
      if (l.kind == LabelKind::EdgeId || l.kind == LabelKind::Piece)
        for (const auto& loop : label_outlines(l, o.font)) w.polyline(loop, true, kEngrave);
  for (const CutterStroke& s : plan.strokes) {
    if (s.perforated && !o.cutter.perforation.empty())
      for (const auto& dash : dash_polyline(s.points, s.closed, o.cutter.perforation))
        w.polyline(dash, false, layer_of(s.tool));
    else
      w.polyline(s.points, s.closed, layer_of(s.tool));
  }
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  std::string text;
  {
    std::ifstream f(file, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  f << with_object_owners(text);
  if (!f.flush()) throw OutputError(file, "cannot write");
  return plan.pen_up_mm;
}

}  // namespace

RenderResult write_dxf(const Sheets& sheets, const std::string& path, const DxfOptions& options) {
  RenderResult result;
  result.files = write_page_files(path, static_cast<int>(sheets.pages.size()),
                                  [&](int i, const std::string& tmp) {
                                    result.pen_up_mm += write_page(sheets.pages[i], tmp, options);
                                  });
  return result;
}

}  // namespace flowfold
