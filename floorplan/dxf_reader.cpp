#include "floorplan/dxf_reader.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "core/error.hpp"

namespace mvp {
namespace {

struct Insert {
  std::string layer;
  std::string block;
  Eigen::Vector2d position;
  Eigen::Vector2d scale;
  double angle_rad;
  int cols, rows;
  double col_spacing, row_spacing;
  bool mirrored;  // extrusion (0, 0, -1): the insert's OCS x axis points along world -x
};

// What a block (or the model space) holds before flattening.
struct Container {
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  std::vector<DxfPolyline> polylines;
  std::vector<Insert> inserts;
};

// Appends the arc from `a` to `b` whose DXF bulge is `bulge` (tan of a quarter of the included angle,
// positive counter-clockwise), excluding `a`.
void appendBulgeArc(std::vector<Eigen::Vector2d>& out, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double bulge, double tolerance) {
  const double chord = (b - a).norm();
  if (!std::isfinite(bulge) || std::abs(bulge) < 1e-9 || chord < 1e-12 || !std::isfinite(chord)) {
    out.push_back(b);
    return;
  }
  const double theta = 4.0 * std::atan(bulge);  // included angle, signed
  const double radius = chord / (2.0 * std::sin(std::abs(theta) / 2.0));
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const Eigen::Vector2d left(-(b - a).y() / chord, (b - a).x() / chord);
  const double apothem = radius * std::cos(theta / 2.0);
  const Eigen::Vector2d centre = mid + (bulge > 0 ? 1.0 : -1.0) * apothem * left;
  const double start = std::atan2(a.y() - centre.y(), a.x() - centre.x());
  const double step = 2.0 * std::acos(std::clamp(1.0 - tolerance / radius, -1.0, 1.0));
  const int n = std::clamp(static_cast<int>(std::ceil(std::abs(theta) / std::max(step, 1e-3))), 1, 512);
  for (int i = 1; i < n; ++i) {
    const double t = start + theta * i / n;
    out.emplace_back(centre + radius * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  out.push_back(b);
}

std::vector<Eigen::Vector2d> circlePoints(const Eigen::Vector2d& c, double r, double from_rad, double sweep_rad,
                                          double tolerance) {
  const double step = 2.0 * std::acos(std::clamp(1.0 - tolerance / r, -1.0, 1.0));
  const int n = std::clamp(static_cast<int>(std::ceil(std::abs(sweep_rad) / std::max(step, 1e-3))), 4, 512);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= n; ++i) {
    const double t = from_rad + sweep_rad * i / n;
    pts.emplace_back(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  return pts;
}

class Collector : public DL_CreationAdapter {
 public:
  Collector(std::string source, const DxfReadOptions& options) : source_(std::move(source)), options_(options) {}

  void addBlock(const DL_BlockData& data) override {
    finishPolyline();
    current_ = &blocks_[data.name];
    current_->base = {data.bpx, data.bpy};
  }
  void endBlock() override {
    finishPolyline();
    current_ = &model_;
  }
  void endSection() override { finishPolyline(); }
  void endSequence() override { finishPolyline(); }

  void addLine(const DL_LineData& data) override {
    finishPolyline();
    add({layer(), {{data.x1, data.y1}, {data.x2, data.y2}}, false});  // LINE is in world coordinates
  }
  void addArc(const DL_ArcData& data) override {
    finishPolyline();
    if (!(data.radius > 0) || !std::isfinite(data.radius)) return;
    double sweep = data.angle2 - data.angle1;
    while (sweep <= 0) sweep += 360.0;
    auto pts = circlePoints({data.cx, data.cy}, data.radius, data.angle1 * M_PI / 180.0, sweep * M_PI / 180.0,
                            options_.arc_tolerance);
    add({layer(), ocsToWorld(std::move(pts)), false});
  }
  void addCircle(const DL_CircleData& data) override {
    finishPolyline();
    if (!(data.radius > 0) || !std::isfinite(data.radius)) return;
    auto pts = circlePoints({data.cx, data.cy}, data.radius, 0.0, 2.0 * M_PI, options_.arc_tolerance);
    pts.pop_back();  // closed: the last point repeats the first
    add({layer(), ocsToWorld(std::move(pts)), true});
  }
  void addPolyline(const DL_PolylineData& data) override {
    finishPolyline();
    // Polyface meshes (64) and polygon meshes (16) are 3D surfaces, not outlines.
    if (data.flags & (16 | 64)) return;
    pending_ = std::make_unique<Pending>();
    pending_->closed = (data.flags & 1) != 0;
    pending_->layer = layer();
    pending_->mirrored = mirrored();
  }
  void addVertex(const DL_VertexData& data) override {
    if (pending_) pending_->vertices.push_back({{data.x, data.y}, data.bulge});
  }
  void addInsert(const DL_InsertData& data) override {
    finishPolyline();
    const Eigen::Vector2d scale(data.sx == 0 ? 1.0 : data.sx, data.sy == 0 ? 1.0 : data.sy);
    current_->inserts.push_back({layer(), data.name, {data.ipx, data.ipy}, scale, data.angle * M_PI / 180.0,
                                 std::max(1, data.cols), std::max(1, data.rows), data.colSp, data.rowSp, mirrored()});
  }

  // Everything of the model space, flattened into world polylines.
  std::vector<DxfPolyline> flatten() {
    finishPolyline();
    std::vector<DxfPolyline> out;
    std::size_t points = 0;
    expand(model_, Eigen::Affine2d::Identity(), "", 0, out, points);
    return out;
  }

 private:
  struct Pending {
    struct Vertex {
      Eigen::Vector2d p;
      double bulge;
    };
    std::vector<Vertex> vertices;
    std::string layer;
    bool closed = false;
    bool mirrored = false;
  };

  std::string layer() { return getAttributes().getLayer(); }
  bool mirrored() {
    const DL_Extrusion* e = getExtrusion();
    return e != nullptr && e->getDirection() != nullptr && e->getDirection()[2] < 0.0;
  }
  std::vector<Eigen::Vector2d> ocsToWorld(std::vector<Eigen::Vector2d> pts) {
    if (mirrored()) {
      for (auto& p : pts) p.x() = -p.x();
    }
    return pts;
  }
  void add(DxfPolyline polyline) {
    for (const auto& p : polyline.points) {
      if (!p.allFinite()) throw Error(source_, "layer " + polyline.layer, "non-finite coordinate in an entity");
    }
    current_->polylines.push_back(std::move(polyline));
  }

  void finishPolyline() {
    if (!pending_) return;
    std::unique_ptr<Pending> p = std::move(pending_);
    if (p->vertices.size() < 2) return;
    DxfPolyline out{p->layer, {p->vertices.front().p}, p->closed};
    const std::size_t n = p->vertices.size();
    const std::size_t edges = p->closed ? n : n - 1;
    for (std::size_t i = 0; i < edges; ++i) {
      const auto& a = p->vertices[i];
      const auto& b = p->vertices[(i + 1) % n];
      appendBulgeArc(out.points, a.p, b.p, a.bulge, options_.arc_tolerance);
    }
    if (p->closed) out.points.pop_back();  // the closing edge ends on the first vertex again
    if (p->mirrored) {
      for (auto& q : out.points) q.x() = -q.x();
    }
    add(std::move(out));
  }

  void expand(const Container& container, const Eigen::Affine2d& transform, const std::string& insert_layer,
              int depth, std::vector<DxfPolyline>& out, std::size_t& points) {
    for (const auto& polyline : container.polylines) {
      points += polyline.points.size();
      if (points > options_.max_points) {
        throw Error(source_, "", "more than " + std::to_string(options_.max_points) +
                                     " points after expanding block inserts; is an INSERT array absurd?");
      }
      DxfPolyline placed{polyline.layer == "0" && !insert_layer.empty() ? insert_layer : polyline.layer, {}, polyline.closed};
      placed.points.reserve(polyline.points.size());
      for (const auto& p : polyline.points) placed.points.push_back(transform * p);
      out.push_back(std::move(placed));
    }
    for (const auto& insert : container.inserts) {
      const auto block = blocks_.find(insert.block);
      if (block == blocks_.end()) {
        throw Error(source_, "layer " + insert.layer, "INSERT references an undefined block '" + insert.block + "'");
      }
      if (depth >= options_.max_block_depth) {
        throw Error(source_, "block " + insert.block, "blocks nested deeper than " +
                                                           std::to_string(options_.max_block_depth) + " (recursive?)");
      }
      if (static_cast<double>(insert.cols) * insert.rows > 1e5) {
        throw Error(source_, "block " + insert.block, "INSERT array of more than 100000 copies");
      }
      const std::string layer = insert.layer == "0" && !insert_layer.empty() ? insert_layer : insert.layer;
      for (int r = 0; r < insert.rows; ++r) {
        for (int c = 0; c < insert.cols; ++c) {
          // OCS placement: translate to the insertion point, rotate, offset the array cell, scale, and
          // move the block's base point to the origin.
          Eigen::Affine2d local = Eigen::Translation2d(insert.position) * Eigen::Rotation2Dd(insert.angle_rad) *
                                  Eigen::Translation2d(c * insert.col_spacing, r * insert.row_spacing) *
                                  Eigen::Scaling(insert.scale) * Eigen::Translation2d(-block->second.base);
          if (insert.mirrored) local = Eigen::Scaling(Eigen::Vector2d(-1.0, 1.0)) * local;
          expand(block->second, transform * local, layer, depth + 1, out, points);
        }
      }
    }
  }

  std::string source_;
  DxfReadOptions options_;
  Container model_;
  std::map<std::string, Container> blocks_;
  Container* current_ = &model_;
  std::unique_ptr<Pending> pending_;
};

}  // namespace

std::vector<DxfPolyline> readDxfPolylines(const std::string& text, const std::string& source,
                                          const DxfReadOptions& options) {
  Collector collector(source, options);
  std::istringstream stream(text);
  DL_Dxf dxf;
  try {
    if (!dxf.in(stream, &collector)) throw Error(source, "", "dxflib could not read the file");
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(source, "", std::string("malformed DXF: ") + e.what());
  }
  return collector.flatten();
}

}  // namespace mvp
