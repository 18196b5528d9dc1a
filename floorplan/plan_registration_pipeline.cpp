#include "floorplan/plan_registration_pipeline.hpp"

#include <cmath>

#include "floorplan/canonicalize.hpp"
#include "floorplan/face_side_check.hpp"

namespace mvp {

RegistrationSummary RegisteredPlan::summary() const {
  return {registration.offset_m.x(), registration.offset_m.y(), registration.yaw_rad * 180.0 / M_PI, registration.overlap};
}

RegisteredPlan registerCadPlan(const FloorPlan& cad, const FloorPlan& raster, const RegistrationOptions& options) {
  RegisteredPlan out;
  out.registration = registerToRaster(cad.faces, raster, options);
  out.faces = canonicalizeFaces(keepFreeSidePieces(out.registration.apply(cad.faces), raster));
  return out;
}

}  // namespace mvp
