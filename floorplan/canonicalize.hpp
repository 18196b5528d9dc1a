#pragma once
// Canonical face set, the form association matches against: collinear spans merged, duplicates folded
// into one, short fragments dropped, classes resolved (exterior wins over interior when merged spans
// disagree), ids assigned in a deterministic order.
#include <vector>

#include "floorplan/wall_face.hpp"

namespace mvp {

struct CanonicalizeOptions {
  double merge_angle_deg = 2.0;  // normals closer than this may merge
  double merge_offset_m = 0.03;  // both ends within this of the other face's line
  double merge_gap_m = 0.05;     // spans separated along the line by at most this
  double min_face_length_m = 0.30;
};

std::vector<WallFace> canonicalizeFaces(std::vector<WallFace> faces, const CanonicalizeOptions& options = {});

// Merge of the class labels of two spans of one face.
WallClass mergedClass(WallClass a, WallClass b);

}  // namespace mvp
