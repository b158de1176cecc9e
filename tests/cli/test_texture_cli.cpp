// Textures through the command line, as a user runs it: JPEG-textured models to PDF (each image embedded
// once, found in the PDF's own image dictionaries), and a broken JPEG that gives one warning line and still a sheet.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_support.h"
#include "support/test_models.h"

using namespace flowfold::test;

namespace {

// Appended rather than "'" + s + "'": g++ 12 warns falsely (-Wrestrict) on that operator+ chain at -O2.
std::string quoted(const std::filesystem::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

/// The image XObjects of a PDF Cairo wrote (no object streams: every dictionary is plain text), each as the
/// text of its dictionary. poppler's `pdfimages -list` does not see images drawn through tiling patterns,
/// which is how textures are painted, so the file is read directly (and checked by `qpdf --check`).
std::vector<std::string> pdf_image_dicts(const std::string& pdf) {
  std::vector<std::string> dicts;
  for (size_t at = pdf.find("/Subtype /Image"); at != std::string::npos; at = pdf.find("/Subtype /Image", at + 1)) {
    const size_t open = pdf.rfind("<<", at), close = pdf.find(">>", at);
    if (open != std::string::npos && close != std::string::npos) dicts.push_back(pdf.substr(open, close - open));
  }
  return dicts;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("texture CLI: assimp's JPEG-textured spider prints to a PDF that embeds each JPEG once") {
  const std::filesystem::path model = fetched_model("assimp-testmodels/root/usr/share/assimp/models/OBJ/spider.obj");
  if (model.empty()) {
    MESSAGE("FLOWFOLD_TEST_MODELS (assimp's spider) missing: skipped");
    return;
  }
  // The distinct map_Kd images of its MTL.
  std::set<std::string> maps;
  std::ifstream mtl(model.parent_path() / "spider.mtl");
  for (std::string line; std::getline(mtl, line);)
    if (line.rfind("map_Kd", 0) == 0) maps.insert(line.substr(line.find_last_of(" \\") + 1));
  REQUIRE(maps.size() >= 3);
  const std::filesystem::path dir = scratch_dir("texture-cli-spider");
  const CommandResult r = run_flowfold(quoted(model) + " -o " + quoted(dir / "spider.pdf"));
  CAPTURE(r.out);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("warning: texture") == std::string::npos);  // no texture warning
  const int qpdf = run_command("qpdf --check " + quoted(dir / "spider.pdf"), Stderr::kDiscard).code;
  if (qpdf != 127) CHECK(qpdf == 0);  // 127: qpdf not installed
  // Many pages and faces, yet each image at most once, embedded as the JPEG itself.
  const std::vector<std::string> images = pdf_image_dicts(read_file(dir / "spider.pdf"));
  CAPTURE(images.size());
  CHECK(images.size() >= 3);
  CHECK(images.size() <= maps.size());
  for (const std::string& d : images) CHECK(d.find("/DCTDecode") != std::string::npos);
}

TEST_CASE("texture CLI: the clamped glTF sample TextureTransformTest prints to a PDF qpdf --check passes") {
  const std::filesystem::path model =
      fetched_model("assimp-testmodels/root/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf");
  if (model.empty()) {
    MESSAGE("FLOWFOLD_TEST_MODELS (glTF sample TextureTransformTest) missing: skipped");
    return;
  }
  const std::filesystem::path dir = scratch_dir("texture-cli-transform");
  const CommandResult r = run_flowfold(quoted(model) + " -o " + quoted(dir / "t.pdf") + " --quiet");
  REQUIRE(r.code == 0);
  // Its sampler clamps; the PDF had duplicate /XObject keys (qpdf: "operation succeeded with warnings", exit 3).
  const CommandResult q = run_command("qpdf --check " + quoted(dir / "t.pdf"));
  CAPTURE(q.out);
  if (q.code != 127) CHECK(q.code == 0);
  if (q.code != 127) CHECK(q.out.find("duplicated key") == std::string::npos);
}

TEST_CASE("texture CLI: a truncated JPEG texture is one warning line naming the file, and the sheet is made") {
  const std::filesystem::path dir = scratch_dir("texture-cli-broken");
  {
    std::ofstream obj(dir / "tile.obj");
    obj << "mtllib tile.mtl\nusemtl skin\nv 0 0 0\nv 40 0 0\nv 40 40 0\nv 0 40 0\n"
           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
    std::ofstream mtl(dir / "tile.mtl");
    mtl << "newmtl skin\nKd 0.5 0.5 0.5\nmap_Kd skin.jpg\n";
    // A JPEG cut off after its first header bytes.
    std::ofstream jpg(dir / "skin.jpg", std::ios::binary);
    const unsigned char head[] = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0x00, 0x01, 0x01, 0x00};
    jpg.write(reinterpret_cast<const char*>(head), sizeof head);
  }
  const CommandResult r = run_flowfold(quoted(dir / "tile.obj") + " -o " + quoted(dir / "tile.png"));
  CAPTURE(r.out);
  CHECK(r.code == 0);
  CHECK(std::filesystem::exists(dir / "tile-1.png"));  // the sheet; tile-2.png is the assembly guide
  CHECK(std::filesystem::exists(dir / "tile-2.png"));
  int texture_lines = 0;
  for (const std::string& l : lines_of(r.out))
    if (l.find("skin.jpg") != std::string::npos) {
      ++texture_lines;
      CHECK(l.rfind("flowfold: warning: ", 0) == 0);
      CHECK(l.find("truncated JPEG") != std::string::npos);
    }
  CHECK(texture_lines == 1);
}
