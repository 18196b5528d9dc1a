#pragma once
// The vertex positions of a PLY file (a run's map.ply), for the wall-support test of the evaluation.
// Reads ascii, binary_little_endian and binary_big_endian files; vertex properties of any scalar type, of
// which x, y and z are kept. Elements before "vertex" may only have scalar properties (their size is then
// known); "face" lists after the vertices are never read.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mvp::eval {

// Throws mvp::Error(path, location, reason) on a missing file, a malformed header, no x/y/z properties,
// or a body shorter than the header announces.
std::vector<Eigen::Vector3d> readPlyPoints(const std::string& path);

}  // namespace mvp::eval
