#pragma once
// Volumes by closed form for the configurations the stress generator builds.

#include <functional>
#include <vector>

#include "geom/vec.hpp"

namespace brep::stress {

// The lens common to balls of radii r1, r2 whose centres are d apart.
double ball_lens_volume(double r1, double r2, double d);
// The cap of height h cut from a ball of radius r by a plane (0 <= h <= 2r).
double ball_cap_volume(double r, double h);
// The area common to disks of radii r1, r2 whose centres are d apart.
double disk_lens_area(double r1, double r2, double d);
// The part of a ball of radius r inside an infinite cylinder of radius a through its centre.
double ball_in_cylinder_volume(double r, double a);
// The length of [a0, a1] n [b0, b1] (0 when they do not overlap).
double overlap(double a0, double a1, double b0, double b1);

// An axis-aligned box in a common frame, by its corners.
struct AxisBox {
  geom::Vec3 lo, hi;
};
// The volume of { p : inside(p) } where `inside` is constant on every cell of the grid of all
// the boxes' corner coordinates (a set expression of the boxes): exact up to rounding.
double grid_volume(const std::vector<AxisBox>& boxes, const std::function<bool(const geom::Vec3&)>& inside);

}  // namespace brep::stress
