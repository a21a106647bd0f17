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

int BlendNet::index(int column, int row) const {
  const int c = ((column % columns()) + columns()) % columns();
  return c * rows() + row;
}

geom::Vec3& BlendNet::at(int column, int row) { return points_[static_cast<std::size_t>(index(column, row))]; }
const geom::Vec3& BlendNet::at(int column, int row) const { return points_[static_cast<std::size_t>(index(column, row))]; }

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

}  // namespace brep::connect
