#pragma once
// How well one face set lies on another: the fraction of `faces`' length within a distance of some face of
// `reference` facing the same way (normals within ~25 degrees). Used to check a registered CAD plan
// against the raster-derived faces, and by tests.
#include <vector>

#include "floorplan/wall_face.hpp"

namespace mvp {

struct FaceAgreement {
  double fraction_within = 0.0;  // length-weighted
  double length_m = 0.0;         // total length of `faces`
};

FaceAgreement faceAgreement(const std::vector<WallFace>& faces, const std::vector<WallFace>& reference,
                            double tolerance_m, double sample_spacing_m = 0.02);

}  // namespace mvp
