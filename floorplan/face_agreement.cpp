#include "floorplan/face_agreement.hpp"

#include <algorithm>
#include <cmath>

#include "floorplan/face_index.hpp"

namespace mvp {

FaceAgreement faceAgreement(const std::vector<WallFace>& faces, const std::vector<WallFace>& reference,
                            double tolerance_m, double sample_spacing_m) {
  const FaceIndex index(reference, std::max(1.0, 4.0 * tolerance_m));
  FaceAgreement out;
  double within = 0.0;
  for (const auto& f : faces) {
    const double len = f.length();
    const int n = std::max(1, static_cast<int>(std::ceil(len / sample_spacing_m)));
    const auto same_facing = [&](const WallFace& r) { return r.normal.dot(f.normal) >= 0.9; };
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      hits += index.nearest(f.p0 + (f.p1 - f.p0) * ((i + 0.5) / n), tolerance_m, same_facing).has_value();
    }
    within += len * hits / n;
    out.length_m += len;
  }
  out.fraction_within = out.length_m > 0 ? within / out.length_m : 0.0;
  return out;
}

}  // namespace mvp
