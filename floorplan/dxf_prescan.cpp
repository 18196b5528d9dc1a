#include "floorplan/dxf_prescan.hpp"

#include <algorithm>
#include <charconv>

#include "core/error.hpp"

namespace mvp {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The file as (code, value, line-of-code) pairs.
struct Group {
  int code;
  std::string value;
  std::size_t line;
};

std::vector<Group> readGroups(const std::string& text, const std::string& source) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();  // trailing blank lines
  std::vector<Group> groups;
  groups.reserve(lines.size() / 2);
  for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
    const std::string code_text = trim(lines[i]);
    int code = 0;
    const auto [ptr, ec] = std::from_chars(code_text.data(), code_text.data() + code_text.size(), code);
    if (code_text.empty() || ec != std::errc() || ptr != code_text.data() + code_text.size()) {
      throw Error(source, lineLocation(i + 1), "expected an integer DXF group code, got '" + code_text.substr(0, 40) + "'");
    }
    groups.push_back({code, trim(lines[i + 1]), i + 1});
  }
  if (lines.size() % 2 != 0 || groups.empty() || groups.back().code != 0 || groups.back().value != "EOF") {
    throw Error(source, lineLocation(lines.size()), "truncated DXF: the file does not end with the '0 / EOF' marker");
  }
  return groups;
}

}  // namespace

bool isKnownDxfEntityType(const std::string& type) {
  static const std::set<std::string> known{
      "LINE", "LWPOLYLINE", "POLYLINE", "VERTEX", "SEQEND", "CIRCLE", "ARC", "INSERT", "ATTRIB", "ATTDEF",
      "TEXT", "MTEXT", "HATCH", "DIMENSION", "ARC_DIMENSION", "LEADER", "MLEADER", "MULTILEADER", "SOLID",
      "TRACE", "3DFACE", "POINT", "SPLINE", "ELLIPSE", "XLINE", "RAY", "IMAGE", "VIEWPORT", "REGION",
      "3DSOLID", "BODY", "WIPEOUT", "OLE2FRAME", "OLEFRAME", "TOLERANCE", "MLINE", "SHAPE", "ACAD_TABLE",
      "TABLE", "MESH", "SURFACE", "PLANESURFACE", "EXTRUDEDSURFACE", "PDFUNDERLAY", "DWFUNDERLAY",
      "DGNUNDERLAY", "ACAD_PROXY_ENTITY", "LIGHT", "SUN", "HELIX", "SECTION", "UNDERLAY", "POINTCLOUD",
      "BLOCK", "ENDBLK"};
  return known.count(type) > 0;
}

DxfPrescan prescanDxf(const std::string& text, const std::string& source) {
  const std::vector<Group> groups = readGroups(text, source);
  DxfPrescan out;
  std::string section;
  bool has_entities = false;
  DxfEntityRef* current = nullptr;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    if (g.code == 0) {
      current = nullptr;
      if (g.value == "SECTION") {
        if (i + 1 >= groups.size() || groups[i + 1].code != 2) {
          throw Error(source, lineLocation(g.line), "SECTION without a name (group 2)");
        }
        section = groups[i + 1].value;
        has_entities = has_entities || section == "ENTITIES";
        continue;
      }
      if (g.value == "ENDSEC") {
        section.clear();
        continue;
      }
      if (section != "ENTITIES" && section != "BLOCKS") continue;
      if (g.value == "BLOCK" || g.value == "ENDBLK") continue;
      if (!isKnownDxfEntityType(g.value)) {
        throw Error(source, lineLocation(g.line), "unknown DXF entity type '" + g.value.substr(0, 40) + "'");
      }
      out.entities.push_back({g.value, "0", g.line, section == "BLOCKS"});
      current = &out.entities.back();
      continue;
    }
    if (g.code == 8 && current != nullptr) {
      current->layer = g.value;
      out.layers.insert(g.value);
    }
    if (section == "HEADER" && g.code == 9 && g.value == "$INSUNITS") {
      if (i + 1 >= groups.size() || groups[i + 1].code != 70) {
        throw Error(source, lineLocation(g.line), "$INSUNITS without its value (group 70)");
      }
      const std::string& value = groups[i + 1].value;
      int units = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), units);
      if (ec != std::errc() || ptr != value.data() + value.size()) {
        throw Error(source, lineLocation(groups[i + 1].line), "$INSUNITS is not an integer: '" + value.substr(0, 40) + "'");
      }
      out.insunits = units;
    }
  }
  if (!has_entities) throw Error(source, "", "no ENTITIES section: not a drawing DXF");
  return out;
}

}  // namespace mvp
