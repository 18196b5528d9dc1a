#pragma once
// DXF geometry through dxflib, flattened into polylines in drawing units: LINE, LWPOLYLINE and POLYLINE
// (bulges tessellated as arcs), CIRCLE and ARC, and INSERT with its block transform (nested, arrays,
// mirrored extrusions). Entities on layer "0" inside a block take the layer of the INSERT that places them.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mvp {

struct DxfPolyline {
  std::string layer;
  std::vector<Eigen::Vector2d> points;  // drawing units, world (WCS) coordinates
  bool closed = false;
};

struct DxfReadOptions {
  double arc_tolerance = 0.005;        // max chord sagitta when tessellating arcs, drawing units
  std::size_t max_points = 20'000'000;  // guard against block arrays exploding
  int max_block_depth = 16;
};

// Parses DXF `text` (already checked by prescanDxf); Error naming `source` on malformed content.
std::vector<DxfPolyline> readDxfPolylines(const std::string& text, const std::string& source,
                                          const DxfReadOptions& options);

}  // namespace mvp
