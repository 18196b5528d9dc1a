#pragma once
// Writes small DXF documents for tests: header units, blocks and entities as group-code pairs.
#include <Eigen/Core>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mvp::test {

class DxfBuilder {
 public:
  explicit DxfBuilder(int insunits = 6) : insunits_(insunits) {}

  DxfBuilder& line(const std::string& layer, Eigen::Vector2d a, Eigen::Vector2d b) {
    auto& s = current();
    pair(s, 0, "LINE"), pair(s, 8, layer), num(s, 10, a.x()), num(s, 20, a.y()), num(s, 11, b.x()), num(s, 21, b.y());
    return *this;
  }
  // Vertices with optional bulges (one per vertex, of the edge leaving it).
  DxfBuilder& lwpolyline(const std::string& layer, const std::vector<Eigen::Vector2d>& pts, bool closed,
                         const std::vector<double>& bulges = {}) {
    auto& s = current();
    pair(s, 0, "LWPOLYLINE"), pair(s, 8, layer), pair(s, 90, std::to_string(pts.size())), pair(s, 70, closed ? "1" : "0");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      num(s, 10, pts[i].x()), num(s, 20, pts[i].y());
      if (i < bulges.size() && bulges[i] != 0.0) num(s, 42, bulges[i]);
    }
    return *this;
  }
  DxfBuilder& rectangle(const std::string& layer, Eigen::Vector2d lo, Eigen::Vector2d hi) {
    return lwpolyline(layer, {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, true);
  }
  DxfBuilder& circle(const std::string& layer, Eigen::Vector2d c, double r) {
    auto& s = current();
    pair(s, 0, "CIRCLE"), pair(s, 8, layer), num(s, 10, c.x()), num(s, 20, c.y()), num(s, 40, r);
    return *this;
  }
  DxfBuilder& insert(const std::string& layer, const std::string& block, Eigen::Vector2d at, double angle_deg = 0.0,
                     double scale = 1.0) {
    auto& s = current();
    pair(s, 0, "INSERT"), pair(s, 8, layer), pair(s, 2, block), num(s, 10, at.x()), num(s, 20, at.y());
    num(s, 41, scale), num(s, 42, scale), num(s, 50, angle_deg);
    return *this;
  }
  DxfBuilder& raw(const std::string& groups) {
    current() << groups;
    return *this;
  }
  // Entities added between beginBlock and endBlock go into the block.
  DxfBuilder& beginBlock(const std::string& name, Eigen::Vector2d base = Eigen::Vector2d::Zero()) {
    in_block_ = true;
    pair(blocks_, 0, "BLOCK"), pair(blocks_, 8, "0"), pair(blocks_, 2, name), pair(blocks_, 70, "0");
    num(blocks_, 10, base.x()), num(blocks_, 20, base.y());
    return *this;
  }
  DxfBuilder& endBlock() {
    pair(blocks_, 0, "ENDBLK"), pair(blocks_, 8, "0");
    in_block_ = false;
    return *this;
  }

  std::string str() const {
    std::ostringstream out;
    pair(out, 0, "SECTION"), pair(out, 2, "HEADER");
    if (insunits_ >= 0) pair(out, 9, "$INSUNITS"), pair(out, 70, std::to_string(insunits_));
    pair(out, 0, "ENDSEC");
    pair(out, 0, "SECTION"), pair(out, 2, "BLOCKS");
    out << blocks_.str();
    pair(out, 0, "ENDSEC");
    pair(out, 0, "SECTION"), pair(out, 2, "ENTITIES");
    out << entities_.str();
    pair(out, 0, "ENDSEC");
    pair(out, 0, "EOF");
    return out.str();
  }

 private:
  std::ostringstream& current() { return in_block_ ? blocks_ : entities_; }
  static void pair(std::ostream& s, int code, const std::string& value) { s << code << "\n" << value << "\n"; }
  static void num(std::ostream& s, int code, double value) {
    std::ostringstream v;
    v.precision(12);
    v << value;
    pair(s, code, v.str());
  }

  int insunits_;
  bool in_block_ = false;
  std::ostringstream blocks_, entities_;
};

}  // namespace mvp::test
