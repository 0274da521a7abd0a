// doc_figures.cpp — bl_doc_figures: the figures that README.md and docs/FORMATS.md quote about
// the bundled and generated scenes (leaf bricks, edits per leaf brick), computed by the CPU
// reference, which every backend equals. A figure lives in a marked region of a document,
//   <!-- figures: NAME (bl_doc_figures --write) -->  ...  <!-- /figures -->
// and is written by the generator of NAME below. `--write` recomputes every region and rewrites
// the files; `--check` recomputes and compares (exit 1 on a difference, naming it), and with
// `--quick` only the figures that build in seconds (the bundled scenes and the drops scene at
// voxel sizes >= kQuickVoxel), the rest checked for consistency with the table they quote.
// CTest runs `--check --quick` (tests/CMakeLists.txt: DocFigures).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/generate.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"

namespace {

constexpr double kQuickVoxel = 0.026;  // drops columns at or above it build in ~15 s on 2 cores

struct Figures {
  size_t bricks = 0;
  double editsPerBrick = 0;
};

std::string withCommas(size_t n) {
  std::string s = std::to_string(n), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}
std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}
std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
// The cells of a Markdown table row "| a | b |".
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  return out;
}
std::string rowOf(const std::vector<std::string>& c) {
  std::string out = "|";
  for (const std::string& s : c) out += " " + s + " |";
  return out;
}
std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Context {
  std::string root;
  bool quick = false;
  std::map<std::string, Figures> cache;  // "scene@voxel"
  std::string error;

  // Figures of scene `name` built at `voxel` (0: the scene's own).
  const Figures* figures(const std::string& name, const bl::Scene& scene, double voxel) {
    const std::string key = name + "@" + std::to_string(voxel);
    if (auto it = cache.find(key); it != cache.end()) return &it->second;
    std::fprintf(stderr, "bl_doc_figures: building %s%s ...\n", name.c_str(),
                 voxel ? (" at voxel_size " + std::to_string(voxel)).c_str() : "");
    bl::BuildOptions options;
    options.voxelSize = voxel;
    auto built = bl::reference::construct(scene, options);
    if (!built) {
      error = name + ": " + built.error();
      return nullptr;
    }
    return &(cache[key] = {built->atlas.brickCount(), built->report.editsPerBrick.mean});
  }
  const Figures* drops(double voxel) {
    return figures("drops", bl::dropsScene({.edits = 1024, .seed = 1, .voxelSize = voxel}), voxel);
  }
};

// A generator: the region's new content from its old one; "" with ctx.error on failure. In
// quick mode a cell it does not recompute keeps its old text.
using Generator = std::function<std::string(Context&, const std::string& old)>;

// docs/FORMATS.md, the bundled scenes: | `file` | what | voxel_size | leaf bricks |.
std::string bundledScenes(Context& ctx, const std::string& old) {
  std::string out;
  std::string defaultCount;
  for (const std::string& l : lines(old)) {
    std::vector<std::string> c = cells(l);
    if (c.size() != 4 || c[0].size() < 3 || c[0][0] != '`') {
      out += l + "\n";
      continue;
    }
    const std::string file = c[0].substr(1, c[0].size() - 2);
    auto scene = bl::loadScene(ctx.root + "/scenes/" + file);
    if (!scene) return ctx.error = scene.error(), "";
    const Figures* f = ctx.figures(file, *scene, 0);
    if (!f) return "";
    char voxel[32];
    std::snprintf(voxel, sizeof voxel, "%g", scene->voxelSize);
    c[2] = voxel;
    c[3] = withCommas(f->bricks);
    if (file == "default.json") defaultCount = c[3];
    else if (c[3] == defaultCount) c[3] += " (same as default)";
    out += rowOf(c) + "\n";
  }
  return out;
}

// docs/FORMATS.md, the drops scene (1024 edits, seed 1) at the voxel sizes of its header row:
// leaf bricks and mean edits per leaf brick.
std::string dropsTable(Context& ctx, const std::string& old) {
  std::vector<std::string> ls = lines(old);
  std::vector<std::string> header, bricksRow, meanRow;
  for (const std::string& l : ls) {
    std::vector<std::string> c = cells(l);
    if (c.empty()) continue;
    if (c[0] == "voxel_size") header = c;
    if (c[0] == "leaf bricks") bricksRow = c;
    if (c[0] == "edits per leaf brick (mean)") meanRow = c;
  }
  if (header.size() < 2) return ctx.error = "the drops table has no voxel_size row", "";
  bricksRow.resize(header.size());
  meanRow.resize(header.size());
  bricksRow[0] = "leaf bricks";
  meanRow[0] = "edits per leaf brick (mean)";
  for (size_t i = 1; i < header.size(); ++i) {
    const double voxel = std::atof(header[i].c_str());
    if (!(voxel > 0)) return ctx.error = "bad voxel size '" + header[i] + "'", "";
    if (ctx.quick && voxel < kQuickVoxel) continue;
    const Figures* f = ctx.drops(voxel);
    if (!f) return "";
    bricksRow[i] = withCommas(f->bricks);
    meanRow[i] = oneDecimal(f->editsPerBrick);
  }
  std::vector<std::string> sep(header.size(), "---");
  return rowOf(header) + "\n" + rowOf(sep) + "\n" + rowOf(bricksRow) + "\n" + rowOf(meanRow) +
         "\n";
}

// A cell of the drops table in `formats` (docs/FORMATS.md as it now is: README quotes it).
std::string dropsCell(Context& ctx, const std::string& formats, const std::string& voxel,
                      const std::string& row) {
  std::vector<std::string> header;
  for (const std::string& l : lines(formats)) {
    std::vector<std::string> c = cells(l);
    if (c.empty()) continue;
    if (c[0] == "voxel_size") header = c;
    if (c[0] == row && !header.empty())
      for (size_t i = 1; i < header.size() && i < c.size(); ++i)
        if (header[i] == voxel) return c[i];
  }
  ctx.error = "docs/FORMATS.md's drops table has no '" + row + "' at voxel_size " + voxel;
  return "";
}

// README.md's headline: edits per leaf brick at the seed's largest and smallest sizes.
std::string readmeCulling(Context& ctx, const std::string&) {
  std::ifstream in(ctx.root + "/docs/FORMATS.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string formats = ss.str();
  const std::string bigBricks = dropsCell(ctx, formats, "0.0067", "leaf bricks");
  const std::string big = dropsCell(ctx, formats, "0.0067", "edits per leaf brick (mean)");
  const std::string small = dropsCell(ctx, formats, "0.05", "edits per leaf brick (mean)");
  const std::string smallBricks = dropsCell(ctx, formats, "0.05", "leaf bricks");
  if (!ctx.error.empty()) return "";
  auto thousands = [](const std::string& n) {
    std::string digits;
    for (char ch : n)
      if (ch != ',') digits += ch;
    return std::to_string((std::stoull(digits) + 500) / 1000) + "K";
  };
  return "Exact Lipschitz pruning keeps " + big + " edits per leaf brick on the 1024-edit drops\n"
         "scene at " + thousands(bigBricks) + " bricks (" + small + " at " + thousands(smallBricks) +
         "), against 1024 unculled (docs/FORMATS.md has the table).\n";
}

const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> g = {
      {"bundled-scenes", bundledScenes},
      {"drops", dropsTable},
      {"readme-culling", readmeCulling},
  };
  return g;
}

// Regenerates every region of one file; returns the new text ("" and ctx.error on failure).
std::string regenerate(Context& ctx, const std::string& path, const std::string& text,
                       int& regions) {
  const std::string open = "<!-- figures: ", close = "<!-- /figures -->";
  std::string out;
  size_t at = 0;
  for (size_t m; (m = text.find(open, at)) != std::string::npos;) {
    const size_t nameEnd = text.find(' ', m + open.size());
    const size_t bodyStart = text.find("-->", m);
    const size_t end = text.find(close, m);
    if (nameEnd == std::string::npos || bodyStart == std::string::npos ||
        end == std::string::npos) {
      ctx.error = path + ": an unterminated figures region";
      return "";
    }
    const std::string name = text.substr(m + open.size(), nameEnd - m - open.size());
    auto g = generators().find(name);
    if (g == generators().end()) {
      ctx.error = path + ": unknown figures region '" + name + "'";
      return "";
    }
    const size_t body = text.find('\n', bodyStart) + 1;
    const std::string content = g->second(ctx, text.substr(body, end - body));
    if (!ctx.error.empty()) {
      ctx.error = path + ", figures " + name + ": " + ctx.error;
      return "";
    }
    out += text.substr(at, body - at) + content;
    at = end;
    ++regions;
  }
  return out + text.substr(at);
}

}  // namespace

int main(int argc, char** argv) {
  Context ctx;
  bool write = false, check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--write") write = true;
    else if (a == "--check") check = true;
    else if (a == "--quick") ctx.quick = true;
    else if (a == "--root" && i + 1 < argc) ctx.root = argv[++i];
    else {
      std::fprintf(stderr, "usage: bl_doc_figures --write|--check [--quick] --root SOURCE_DIR\n");
      return 2;
    }
  }
  if (write == check || ctx.root.empty() || (write && ctx.quick)) {
    std::fprintf(stderr, "usage: bl_doc_figures --write|--check [--quick] --root SOURCE_DIR\n");
    return 2;
  }
  // Every region's name first, so that a typo fails before minutes of building.
  for (const char* doc : {"docs/FORMATS.md", "README.md"}) {
    std::ifstream in(ctx.root + "/" + doc, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str(), open = "<!-- figures: ";
    for (size_t m = 0; (m = text.find(open, m)) != std::string::npos; m += open.size()) {
      const size_t nameEnd = text.find(' ', m + open.size());
      const std::string name = text.substr(m + open.size(), nameEnd - m - open.size());
      if (!generators().count(name)) {
        std::fprintf(stderr, "bl_doc_figures: %s: unknown figures region '%s'\n", doc,
                     name.c_str());
        return 2;
      }
    }
  }
  int differ = 0;
  for (const char* doc : {"docs/FORMATS.md", "README.md"}) {
    const std::string path = ctx.root + "/" + doc;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "bl_doc_figures: %s: cannot read\n", path.c_str());
      return 2;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    int regions = 0;
    const std::string now = regenerate(ctx, doc, ss.str(), regions);
    if (!ctx.error.empty()) {
      std::fprintf(stderr, "bl_doc_figures: %s\n", ctx.error.c_str());
      return 2;
    }
    if (regions == 0) {
      std::fprintf(stderr, "bl_doc_figures: %s: no figures regions\n", doc);
      return 2;
    }
    if (now == ss.str()) continue;
    if (write) {
      std::ofstream(path, std::ios::binary) << now;
      std::fprintf(stderr, "bl_doc_figures: rewrote %s\n", doc);
    } else {
      const std::vector<std::string> a = lines(ss.str()), b = lines(now);
      for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
        const std::string x = i < a.size() ? a[i] : "", y = i < b.size() ? b[i] : "";
        if (x == y) continue;
        std::fprintf(stderr, "%s:%zu: the document says\n  %s\nbut the code gives\n  %s\n", doc,
                     i + 1, x.c_str(), y.c_str());
        break;
      }
      ++differ;
    }
  }
  if (differ)
    std::fprintf(stderr, "bl_doc_figures: stale figures; run bl_doc_figures --write --root .\n");
  return differ ? 1 : 0;
}
