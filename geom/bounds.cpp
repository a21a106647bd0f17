#include "geom/bounds.hpp"

#include "geom/splitting.hpp"

namespace brep::geom {

template <int Dim>
Box<Dim> control_box(const NurbsCurve<Dim>& c) {
  Box<Dim> box;
  for (int i = 0; i < c.size(); ++i) box.extend(c.control_point(i));
  return box;
}

Box3 control_box(const NurbsSurface& s) {
  Box3 box;
  for (const Vec4& h : s.homogeneous_points()) box.extend(Vec3(h.head<3>() / h[3]));
  return box;
}

template <int Dim>
std::vector<Box<Dim>> bezier_boxes(const NurbsCurve<Dim>& c) {
  std::vector<Box<Dim>> out;
  for (const auto& seg : bezier_segments(c)) out.push_back(control_box(seg));
  return out;
}

std::vector<Box3> bezier_boxes(const NurbsSurface& s) {
  std::vector<Box3> out;
  for (const auto& patch : bezier_patches(s)) out.push_back(patch.control_box());
  return out;
}

template <int Dim>
Box<Dim> tight_box(const NurbsCurve<Dim>& c) {
  Box<Dim> box;
  for (const auto& b : bezier_boxes(c)) box.extend(b);
  return box;
}

Box3 tight_box(const NurbsSurface& s) {
  Box3 box;
  for (const auto& b : bezier_boxes(s)) box.extend(b);
  return box;
}

template Box<2> control_box(const NurbsCurve<2>&);
template Box<3> control_box(const NurbsCurve<3>&);
template std::vector<Box<2>> bezier_boxes(const NurbsCurve<2>&);
template std::vector<Box<3>> bezier_boxes(const NurbsCurve<3>&);
template Box<2> tight_box(const NurbsCurve<2>&);
template Box<3> tight_box(const NurbsCurve<3>&);

}  // namespace brep::geom
