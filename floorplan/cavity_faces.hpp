#pragma once
// Facade faces no camera can see: an exterior face whose free side is, over most of its length, closed off
// by an opposite face nearer than a cavity width (the air gap between a facade wall and its cladding). Such
// a face is no candidate for a detected wall: a wall fitted from inside lies on the face that closes the
// cavity off, and the hidden one, parallel to it and facing the same way a wall's thickness behind, only
// draws wrong matches and same-class competitors. Interior cavities (double partitions) stay: partitions
// are moved or left out on site, which opens a drawn cavity to view (the simulator's as-built sites do).
#include <vector>

#include "floorplan/wall_face.hpp"

namespace mvp {

// Fraction of `face`'s length whose free side meets an opposite face (normals within 10 deg of
// anti-parallel) at most `width_m` in front of it.
double cavityFraction(const WallFace& face, const std::vector<WallFace>& faces, double width_m);

// `faces` without the exterior ones whose cavity fraction is at least a half; all of them when width_m is 0.
std::vector<WallFace> withoutCavityFaces(const std::vector<WallFace>& faces, double width_m);

}  // namespace mvp
