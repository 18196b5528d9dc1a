#pragma once
// A CAD plan brought into a raster plan's frame: registration (registration.hpp), then the faces moved,
// cut to the parts that face free raster space, and canonicalized again in the plan frame.
#include "floorplan/faces_json.hpp"
#include "floorplan/floor_plan.hpp"
#include "floorplan/registration.hpp"

namespace mvp {

struct RegisteredPlan {
  PlanRegistration registration;
  std::vector<WallFace> faces;  // plan frame, canonical
  RegistrationSummary summary() const;
};

RegisteredPlan registerCadPlan(const FloorPlan& cad, const FloorPlan& raster, const RegistrationOptions& options = {});

}  // namespace mvp
