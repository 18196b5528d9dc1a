#pragma once
// How two wall segments in the plan (2D, metres) relate: the quantities the wall evaluation thresholds.
#include <Eigen/Core>

namespace mvp::eval {

struct Segment2 {
  Eigen::Vector2d p0;
  Eigen::Vector2d p1;
  double length() const { return (p1 - p0).norm(); }
};

// Angle between the two segments' lines, undirected, degrees in [0, 90].
double lineAngleDeg(const Segment2& a, const Segment2& b);

// Mean, along `segment`, of the distance to the infinite line through `line`.
double meanDistanceToLine(const Segment2& segment, const Segment2& line);

// Length of `segment`'s projection onto `line` that falls within `line`'s extent, metres.
double overlapLength(const Segment2& segment, const Segment2& line);

// Signed angle from `line`'s line to `segment`'s, degrees in (-90, 90] (counter-clockwise positive).
double signedLineAngleDeg(const Segment2& segment, const Segment2& line);

// Mean, along `segment`, of its offset from the line through `line` along `normal` (unit): positive on
// the side the normal points to.
double meanOffsetAlong(const Segment2& segment, const Segment2& line, const Eigen::Vector2d& normal);

// Horizontal distance of point p to the segment (to the nearest point of it, endpoints included).
double distanceToSegment(const Eigen::Vector2d& p, const Segment2& segment);

}  // namespace mvp::eval
