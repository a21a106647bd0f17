#include "io_step/occt_geometry.hpp"

#include <fmt/format.h>

#include <Geom2dConvert.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomConvert.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include "base/error.hpp"
#include "geom/clamping.hpp"
#include "geom/hermite_fit.hpp"
#include "geom/line_segment.hpp"
#include "geom/splitting.hpp"

namespace brep::io {

namespace {

// The engine's flat knot vector as OCCT's distinct knots and multiplicities.
void to_knots_and_mults(const std::vector<double>& flat, TColStd_Array1OfReal& knots, TColStd_Array1OfInteger& mults) {
  std::vector<double> k;
  std::vector<int> m;
  for (double x : flat) {
    if (!k.empty() && k.back() == x) {
      ++m.back();
    } else {
      k.push_back(x);
      m.push_back(1);
    }
  }
  knots.Resize(1, static_cast<int>(k.size()), false);
  mults.Resize(1, static_cast<int>(m.size()), false);
  for (std::size_t i = 0; i < k.size(); ++i) {
    knots.SetValue(static_cast<int>(i) + 1, k[i]);
    mults.SetValue(static_cast<int>(i) + 1, m[i]);
  }
}

// OCCT's distinct knots and multiplicities flattened. For a periodic entity, the n + 1 knots
// of one period: the first knot's multiplicity counts once, at the start.
std::vector<double> flat_knots(const TColStd_Array1OfReal& knots, const TColStd_Array1OfInteger& mults,
                               bool periodic) {
  std::vector<double> out;
  std::size_t count = 1;
  for (int i = mults.Lower(); i <= mults.Upper(); ++i) count += static_cast<std::size_t>(mults(i));
  out.reserve(count);
  const int last = periodic ? knots.Upper() - 1 : knots.Upper();
  for (int i = knots.Lower(); i <= last; ++i) out.insert(out.end(), static_cast<std::size_t>(mults(i)), knots(i));
  if (periodic) out.push_back(knots(knots.Upper()));
  return out;
}

// OCCT's periodic B-splines count the first knot's multiplicity m differently from
// geom::periodic_curve: the engine's pole i is OCCT's pole i - (m - 1), cyclically (found by
// comparing evaluations, tests/oracle). Returns that shift.
int periodic_pole_shift(const TColStd_Array1OfInteger& mults) { return mults(mults.Lower()) - 1; }

template <class T>
std::vector<T> rotated(const std::vector<T>& poles, int shift) {
  const std::size_t n = poles.size();
  std::vector<T> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = poles[(i + n - static_cast<std::size_t>(shift) % n) % n];
  return out;
}

template <int Dim, class Pnt>
typename geom::NurbsCurve<Dim>::HPoint homogeneous(const Pnt& p, double w) {
  typename geom::NurbsCurve<Dim>::HPoint h;
  h[0] = w * p.X();
  h[1] = w * p.Y();
  if constexpr (Dim == 3) h[2] = w * p.Z();
  h[Dim] = w;
  return h;
}

template <int Dim, class OcctCurve>
geom::NurbsCurve<Dim> curve_from_occt(const OcctCurve& c, double first, double last) {
  // Read in place: most pcurves and edges of a file are B-splines, and copying their arrays
  // first was a good part of converting them.
  const TColStd_Array1OfReal& knots = c.Knots();
  const TColStd_Array1OfInteger& mults = c.Multiplicities();
  const auto& poles = c.Poles();
  const TColStd_Array1OfReal* weights = c.Weights();
  std::vector<typename geom::NurbsCurve<Dim>::HPoint> points;
  points.reserve(static_cast<std::size_t>(poles.Length()));
  for (int i = poles.Lower(); i <= poles.Upper(); ++i) {
    points.push_back(homogeneous<Dim>(poles(i), weights ? (*weights)(i - poles.Lower() + weights->Lower()) : 1.0));
  }
  const bool periodic = c.IsPeriodic();
  std::vector<double> flat = flat_knots(knots, mults, periodic);
  if (periodic) {
    return geom::periodic_curve_on<Dim>(c.Degree(), flat, rotated(points, periodic_pole_shift(mults)), first, last);
  }
  geom::NurbsCurve<Dim> out = geom::clamped_curve<Dim>(c.Degree(), std::move(flat), std::move(points));
  first = std::max(first, out.first_param());
  last = std::min(last, out.last_param());
  if (first == out.first_param() && last == out.last_param()) return out;
  return geom::segment(out, first, last);
}

}  // namespace

Handle(Geom_BSplineCurve) to_occt(const geom::NurbsCurve3& c) {
  TColgp_Array1OfPnt poles(1, c.size());
  TColStd_Array1OfReal weights(1, c.size());
  for (int i = 0; i < c.size(); ++i) {
    const geom::Vec3 p = c.control_point(i);
    poles.SetValue(i + 1, gp_Pnt(p.x(), p.y(), p.z()));
    weights.SetValue(i + 1, c.weight(i));
  }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  to_knots_and_mults(c.knots(), knots, mults);
  return new Geom_BSplineCurve(poles, weights, knots, mults, c.degree());
}

Handle(Geom2d_BSplineCurve) to_occt(const geom::NurbsCurve2& c) {
  TColgp_Array1OfPnt2d poles(1, c.size());
  TColStd_Array1OfReal weights(1, c.size());
  for (int i = 0; i < c.size(); ++i) {
    const geom::Vec2 p = c.control_point(i);
    poles.SetValue(i + 1, gp_Pnt2d(p.x(), p.y()));
    weights.SetValue(i + 1, c.weight(i));
  }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  to_knots_and_mults(c.knots(), knots, mults);
  return new Geom2d_BSplineCurve(poles, weights, knots, mults, c.degree());
}

Handle(Geom_BSplineSurface) to_occt(const geom::NurbsSurface& s) {
  TColgp_Array2OfPnt poles(1, s.count_u(), 1, s.count_v());
  TColStd_Array2OfReal weights(1, s.count_u(), 1, s.count_v());
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) {
      const geom::Vec3 p = s.control_point(i, j);
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x(), p.y(), p.z()));
      weights.SetValue(i + 1, j + 1, s.weight(i, j));
    }
  }
  TColStd_Array1OfReal ku(1, 1), kv(1, 1);
  TColStd_Array1OfInteger mu(1, 1), mv(1, 1);
  to_knots_and_mults(s.knots_u(), ku, mu);
  to_knots_and_mults(s.knots_v(), kv, mv);
  return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, s.degree_u(), s.degree_v());
}

geom::NurbsCurve3 from_occt(const Geom_BSplineCurve& c) {
  return curve_from_occt<3>(c, c.FirstParameter(), c.LastParameter());
}
geom::NurbsCurve2 from_occt(const Geom2d_BSplineCurve& c) {
  return curve_from_occt<2>(c, c.FirstParameter(), c.LastParameter());
}
geom::NurbsCurve3 from_occt(const Geom_BSplineCurve& c, double first, double last) {
  return curve_from_occt<3>(c, first, last);
}
geom::NurbsCurve2 from_occt(const Geom2d_BSplineCurve& c, double first, double last) {
  return curve_from_occt<2>(c, first, last);
}

geom::NurbsSurface from_occt(const Geom_BSplineSurface& s) {
  TColStd_Array1OfReal ku(1, s.NbUKnots()), kv(1, s.NbVKnots());
  TColStd_Array1OfInteger mu(1, s.NbUKnots()), mv(1, s.NbVKnots());
  s.UKnots(ku);
  s.VKnots(kv);
  s.UMultiplicities(mu);
  s.VMultiplicities(mv);
  const int nu = s.NbUPoles();
  const int nv = s.NbVPoles();
  const int shift_u = s.IsUPeriodic() ? periodic_pole_shift(mu) : 0;
  const int shift_v = s.IsVPeriodic() ? periodic_pole_shift(mv) : 0;
  std::vector<geom::Vec4> net;
  net.reserve(static_cast<std::size_t>(nu * nv));
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int oi = 1 + (i + nu - shift_u % nu) % nu;
      const int oj = 1 + (j + nv - shift_v % nv) % nv;
      const gp_Pnt p = s.Pole(oi, oj);
      const double w = s.Weight(oi, oj);
      net.emplace_back(w * p.X(), w * p.Y(), w * p.Z(), w);
    }
  }
  const geom::SurfaceKnots u{s.UDegree(), flat_knots(ku, mu, s.IsUPeriodic()), s.IsUPeriodic()};
  const geom::SurfaceKnots v{s.VDegree(), flat_knots(kv, mv, s.IsVPeriodic()), s.IsVPeriodic()};
  return geom::clamped_surface(u, v, s.NbUPoles(), s.NbVPoles(), std::move(net));
}

geom::NurbsCurve3 trimmed_from_occt(const Handle(Geom_Curve)& curve, double first, double last) {
  // A trimmed curve has its basis curve's parameter.
  Handle(Geom_Curve) c = curve;
  while (const Handle(Geom_TrimmedCurve) t = Handle(Geom_TrimmedCurve)::DownCast(c)) c = t->BasisCurve();
  if (const Handle(Geom_BSplineCurve) bs = Handle(Geom_BSplineCurve)::DownCast(c); !bs.IsNull()) return from_occt(*bs, first, last);
  if (c->DynamicType() == STANDARD_TYPE(Geom_Line)) {
    const gp_Pnt a = c->Value(first), b = c->Value(last);
    return geom::line_segment<3>(geom::Vec3(a.X(), a.Y(), a.Z()), geom::Vec3(b.X(), b.Y(), b.Z()), first, last);
  }
  return from_occt(*GeomConvert::CurveToBSplineCurve(new Geom_TrimmedCurve(c, first, last)));
}

geom::NurbsCurve2 trimmed_from_occt(const Handle(Geom2d_Curve)& curve, double first, double last) {
  Handle(Geom2d_Curve) c = curve;
  while (const Handle(Geom2d_TrimmedCurve) t = Handle(Geom2d_TrimmedCurve)::DownCast(c)) c = t->BasisCurve();
  if (const Handle(Geom2d_BSplineCurve) bs = Handle(Geom2d_BSplineCurve)::DownCast(c); !bs.IsNull()) {
    return from_occt(*bs, first, last);
  }
  if (c->DynamicType() == STANDARD_TYPE(Geom2d_Line)) {
    const gp_Pnt2d a = c->Value(first), b = c->Value(last);
    return geom::line_segment<2>(geom::Vec2(a.X(), a.Y()), geom::Vec2(b.X(), b.Y()), first, last);
  }
  return from_occt(*Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(c, first, last)));
}

geom::NurbsCurve3 transformed(const geom::NurbsCurve3& c, const gp_Trsf& t) {
  std::vector<geom::Vec4> points = c.homogeneous_points();
  for (geom::Vec4& h : points) {
    gp_XYZ p(h.x() / h.w(), h.y() / h.w(), h.z() / h.w());
    t.Transforms(p);
    h.head<3>() = h.w() * geom::Vec3(p.X(), p.Y(), p.Z());
  }
  return geom::NurbsCurve3::from_homogeneous(c.degree(), c.knots(), std::move(points));
}

geom::NurbsCurve2 fitted_from_occt(const Handle(Geom2d_Curve)& c, double first, double last, double tolerance) {
  const auto vec = [](const gp_XY& p) { return geom::Vec2(p.X(), p.Y()); };
  const geom::JetCurve jets{.value = [&](double t) { return vec(c->Value(t).XY()); },
                            .jet = [&](double t) {
                              gp_Pnt2d p;
                              gp_Vec2d d1, d2, d3;
                              c->D3(t, p, d1, d2, d3);
                              return geom::Jet2{vec(p.XY()), vec(d1.XY()), vec(d2.XY()), vec(d3.XY())};
                            }};
  constexpr int kMostSpans = 256;
  int spans = kMostSpans;
  std::optional<geom::NurbsCurve2> fit = geom::hermite_fit(jets, first, last, {}, {}, tolerance, spans);
  if (!fit) {
    throw Error(ErrorCode::kNotConverged,
                fmt::format("a {} pcurve does not fit within {} in {} spans", c->DynamicType()->Name(), tolerance, kMostSpans));
  }
  return *fit;
}

}  // namespace brep::io
