#include "geom/line_segment.hpp"

namespace brep::geom {

template <int Dim>
NurbsCurve<Dim> line_segment(const typename NurbsCurve<Dim>::Point& a, const typename NurbsCurve<Dim>::Point& b,
                             double t0, double t1) {
  return NurbsCurve<Dim>(1, {t0, t0, t1, t1}, {a, b});
}

template NurbsCurve<2> line_segment<2>(const Vec2&, const Vec2&, double, double);
template NurbsCurve<3> line_segment<3>(const Vec3&, const Vec3&, double, double);

}  // namespace brep::geom
