#pragma once
// The connection surface as the seed builds it: small blends side by side around the
// connection curves. Each blend is bicubic, Bezier along the curves (u) and a uniform cubic
// B-spline across (v, from C0 at v = 0 to C1 at v = 1); neighbours share their boundary column
// (eq. 12), so the net is a ring of 3 x pieces columns by `rows` rows.

#include <vector>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

// Blends per segment of the connection curves: one per third, so that the seed's G1 points (the
// images of a segment's boundary control points, at thirds) are the blends' corners, and the
// curves trued up to the faces there (curve_fit_to_face) have a cubic piece per blend.
constexpr int kBlendsPerSegment = 3;

class BlendNet {
 public:
  // Throws brep::Error for fewer than 1 piece or spans_v below 1.
  BlendNet(int pieces, int spans_v);

  int pieces() const { return pieces_; }
  int spans_v() const { return spans_v_; }
  int rows() const { return spans_v_ + 3; }
  int columns() const { return 3 * pieces_; }  // column 3 x pieces is column 0 again
  // Columns wrap around the ring (-1 is the last); read in every blend's inner loops, so inline.
  geom::Vec3& at(int column, int row) { return points_[index(column, row)]; }
  const geom::Vec3& at(int column, int row) const { return points_[index(column, row)]; }

  // Blend i on [0, 1]^2 (4 x rows control points).
  geom::NurbsSurface piece(int i) const;
  // Every blend in one surface: u over [0, pieces] with triple knots between blends, v over
  // [0, 1]; blend i on [i, i + 1] x [0, 1].
  geom::NurbsSurface surface() const;
  // The v knot vector every blend has.
  std::vector<double> knots_v() const;

 private:
  std::size_t index(int column, int row) const {
    const int n = columns();
    const int c = column >= 0 && column < n ? column : ((column % n) + n) % n;
    return static_cast<std::size_t>(c * rows() + row);
  }
  int pieces_ = 0;
  int spans_v_ = 0;
  std::vector<geom::Vec3> points_;
};

// The net's outer rows moved onto new curves (Bezier pieces with triple knots, one per blend,
// as curve_fit_to_face makes them), the rows next to them moved with them so that every cross
// tangent stays what it was. Throws brep::Error when a curve's pieces do not match the net's.
void move_onto_curves(BlendNet& net, const geom::NurbsCurve3& c0, const geom::NurbsCurve3& c1);

}  // namespace brep::connect
