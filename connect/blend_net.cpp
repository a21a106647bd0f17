#include "connect/blend_net.hpp"

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::connect {

BlendNet::BlendNet(int pieces, int spans_v) : pieces_(pieces), spans_v_(spans_v) {
  if (pieces < 1 || spans_v < 1) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("blend net: {} pieces of {} spans across", pieces, spans_v));
  }
  points_.assign(static_cast<std::size_t>(columns() * rows()), geom::Vec3::Zero());
}

std::vector<double> BlendNet::knots_v() const {
  std::vector<double> k{0, 0, 0, 0};
  for (int s = 1; s < spans_v_; ++s) k.push_back(static_cast<double>(s) / spans_v_);
  k.insert(k.end(), {1, 1, 1, 1});
  return k;
}

geom::NurbsSurface BlendNet::piece(int i) const {
  std::vector<geom::Vec3> p;
  for (int c = 0; c < 4; ++c) {
    for (int l = 0; l < rows(); ++l) p.push_back(at(3 * i + c, l));
  }
  return geom::NurbsSurface(3, 3, {0, 0, 0, 0, 1, 1, 1, 1}, knots_v(), 4, rows(), p);
}

geom::NurbsSurface BlendNet::surface() const {
  std::vector<double> ku{0, 0, 0, 0};
  for (int i = 1; i < pieces_; ++i) ku.insert(ku.end(), {double(i), double(i), double(i)});
  ku.insert(ku.end(), {double(pieces_), double(pieces_), double(pieces_), double(pieces_)});
  std::vector<geom::Vec3> p;
  for (int c = 0; c <= columns(); ++c) {
    for (int l = 0; l < rows(); ++l) p.push_back(at(c, l));
  }
  return geom::NurbsSurface(3, 3, ku, knots_v(), columns() + 1, rows(), p);
}

void move_onto_curves(BlendNet& net, const geom::NurbsCurve3& c0, const geom::NurbsCurve3& c1) {
  for (const geom::NurbsCurve3* c : {&c0, &c1}) {
    if (c->degree() != 3 || c->size() != net.columns() + 1) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("blend net: a curve of degree {} with {} control points for {} blends", c->degree(),
                              c->size(), net.pieces()));
    }
  }
  const int last = net.rows() - 1;
  for (int column = 0; column < net.columns(); ++column) {
    const geom::Vec3 d0 = c0.control_point(column) - net.at(column, 0);
    const geom::Vec3 d1 = c1.control_point(column) - net.at(column, last);
    net.at(column, 0) += d0;
    net.at(column, 1) += d0;
    net.at(column, last) += d1;
    net.at(column, last - 1) += d1;
  }
}

}  // namespace brep::connect
