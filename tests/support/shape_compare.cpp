#include "tests/support/shape_compare.hpp"

#include <algorithm>

#include "geom/bounds.hpp"

namespace brep::test {

template <int Dim>
double max_curve_difference(const geom::NurbsCurve<Dim>& a, const geom::NurbsCurve<Dim>& b, int samples,
                            const std::function<double(double)>& map) {
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double u = a.first_param() + (a.last_param() - a.first_param()) * i / (samples - 1);
    const double ub = map ? map(u) : u;
    worst = std::max(worst, (a.evaluate(u) - b.evaluate(ub)).norm());
  }
  return worst;
}

double max_surface_difference(const geom::NurbsSurface& a, const geom::NurbsSurface& b, int samples,
                              const std::function<geom::Vec2(geom::Vec2)>& map) {
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double u = a.first_u() + (a.last_u() - a.first_u()) * i / (samples - 1);
    for (int j = 0; j < samples; ++j) {
      const double v = a.first_v() + (a.last_v() - a.first_v()) * j / (samples - 1);
      const geom::Vec2 uv = map ? map(geom::Vec2(u, v)) : geom::Vec2(u, v);
      worst = std::max(worst, (a.evaluate(u, v) - b.evaluate(uv.x(), uv.y())).norm());
    }
  }
  return worst;
}

template <int Dim>
double net_size(const geom::NurbsCurve<Dim>& c) {
  return geom::control_box(c).diagonal();
}

double net_size(const geom::NurbsSurface& s) { return geom::control_box(s).diagonal(); }

template double max_curve_difference(const geom::NurbsCurve<2>&, const geom::NurbsCurve<2>&, int,
                                     const std::function<double(double)>&);
template double max_curve_difference(const geom::NurbsCurve<3>&, const geom::NurbsCurve<3>&, int,
                                     const std::function<double(double)>&);
template double net_size(const geom::NurbsCurve<2>&);
template double net_size(const geom::NurbsCurve<3>&);

}  // namespace brep::test
