#include "tess/predicates.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace brep::tess {

namespace {

// A sum of non-overlapping doubles ordered by increasing magnitude: an exact real number.
class Expansion {
 public:
  Expansion() = default;
  explicit Expansion(double a) {
    if (a != 0.0) terms_.push_back(a);
  }
  static Expansion difference(double a, double b) {
    const double x = a - b;
    const double bv = a - x;
    const double av = x + bv;
    const double y = (a - av) + (bv - b);
    Expansion e;
    if (y != 0.0) e.terms_.push_back(y);
    if (x != 0.0) e.terms_.push_back(x);
    return e;
  }

  Expansion operator+(const Expansion& other) const {
    Expansion sum = *this;
    for (double t : other.terms_) sum.grow(t);
    return sum;
  }
  Expansion operator-(const Expansion& other) const {
    Expansion sum = *this;
    for (double t : other.terms_) sum.grow(-t);
    return sum;
  }
  Expansion operator*(const Expansion& other) const {
    Expansion product;
    for (double a : terms_) {
      for (double b : other.terms_) {
        const double p = a * b;
        product.grow(std::fma(a, b, -p));
        product.grow(p);
      }
    }
    return product;
  }
  int sign() const {
    if (terms_.empty()) return 0;
    return terms_.back() > 0.0 ? 1 : -1;
  }

 private:
  // Adds b exactly (Shewchuk's grow-expansion with zero elimination).
  void grow(double b) {
    std::vector<double> out;
    out.reserve(terms_.size() + 1);
    double q = b;
    for (double e : terms_) {
      const double x = q + e;
      const double bv = x - q;
      const double av = x - bv;
      const double y = (q - av) + (e - bv);
      if (y != 0.0) out.push_back(y);
      q = x;
    }
    if (q != 0.0) out.push_back(q);
    terms_ = std::move(out);
  }

  std::vector<double> terms_;
};

constexpr double kEpsilon = std::numeric_limits<double>::epsilon() / 2.0;
// Shewchuk's first-stage error bounds of the two determinants.
constexpr double kOrientBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kInCircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;

int sign_of(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

}  // namespace

int orient(const geom::Vec2& a, const geom::Vec2& b, const geom::Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  if (std::abs(det) > kOrientBound * (std::abs(left) + std::abs(right))) return sign_of(det);
  const Expansion acx = Expansion::difference(a.x(), c.x());
  const Expansion bcy = Expansion::difference(b.y(), c.y());
  const Expansion acy = Expansion::difference(a.y(), c.y());
  const Expansion bcx = Expansion::difference(b.x(), c.x());
  return (acx * bcy - acy * bcx).sign();
}

int in_circle(const geom::Vec2& a, const geom::Vec2& b, const geom::Vec2& c, const geom::Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                     clift * (adx * bdy - bdx * ady);
  const double permanent = (std::abs(bdx * cdy) + std::abs(cdx * bdy)) * alift +
                           (std::abs(cdx * ady) + std::abs(adx * cdy)) * blift +
                           (std::abs(adx * bdy) + std::abs(bdx * ady)) * clift;
  if (std::abs(det) > kInCircleBound * permanent) return sign_of(det);
  const Expansion ax = Expansion::difference(a.x(), d.x()), ay = Expansion::difference(a.y(), d.y());
  const Expansion bx = Expansion::difference(b.x(), d.x()), by = Expansion::difference(b.y(), d.y());
  const Expansion cx = Expansion::difference(c.x(), d.x()), cy = Expansion::difference(c.y(), d.y());
  const Expansion al = ax * ax + ay * ay;
  const Expansion bl = bx * bx + by * by;
  const Expansion cl = cx * cx + cy * cy;
  return (al * (bx * cy - cx * by) + bl * (cx * ay - ax * cy) + cl * (ax * by - bx * ay)).sign();
}

}  // namespace brep::tess
