// Convex hull of planar points: the length a tape stretched around a cross-section takes.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mnk::measure {

// Perimeter of the convex hull of `points` (Andrew's monotone chain, O(n log n)).
// Fewer than 2 distinct points give 0; two give twice their distance.
double convex_hull_perimeter(std::vector<Eigen::Vector2d> points);

}  // namespace mnk::measure
