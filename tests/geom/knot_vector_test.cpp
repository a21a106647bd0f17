#include "geom/knot_vector.hpp"

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

void expect_knot_error(const std::vector<double>& knots, int degree, std::size_t count, const std::string& fragment) {
  try {
    validate_knots(knots, degree, count, true, "test curve");
    FAIL() << "no error for rule '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidKnots);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test curve"), std::string::npos) << e.what();
  }
}

TEST(KnotVector, ValidationNamesTheRuleThatFailed) {
  expect_knot_error({0, 0, 0, 1, 1}, 2, 3, "knots for 3 control points");
  expect_knot_error({0, 0, 0, 0.7, 0.5, 1, 1, 1}, 2, 5, "decrease at index 4");
  expect_knot_error({0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 7, "multiplicity 4 > degree + 1");
  expect_knot_error({0, 0, 1, 1}, 0, 3, "degree 0");
  expect_knot_error({0, 0, 1, 1}, 2, 1, "too few for degree 2");
  expect_knot_error({0, 1, 2, 3, 4, 5}, 2, 3, "not clamped");
  expect_knot_error({0, 0, 0, std::nan(""), 1, 1, 1}, 2, 4, "not finite");
  expect_knot_error({1, 1, 1, 1, 1, 1}, 2, 3, "multiplicity 6");
  EXPECT_NO_THROW(validate_knots(std::vector<double>{0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 6, true, "ok"));
  EXPECT_NO_THROW(validate_knots(std::vector<double>{0, 1, 2, 3, 4, 5}, 2, 3, false, "unclamped ok"));
}

TEST(KnotVector, SpanSearchHandlesEndsAndRepeatedKnots) {
  const std::vector<double> k{0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1};
  EXPECT_EQ(find_span(k, 2, 0.0), 2);
  EXPECT_EQ(find_span(k, 2, -1.0), 2);
  EXPECT_EQ(find_span(k, 2, 0.3), 3);
  EXPECT_EQ(find_span(k, 2, 0.5), 5);
  EXPECT_EQ(find_span(k, 2, 0.49999), 3);
  EXPECT_EQ(find_span(k, 2, 1.0), 6);
  EXPECT_EQ(find_span(k, 2, 2.0), 6);
  for (double u = 0.0; u <= 1.0; u += 0.01) {
    const int s = find_span(k, 2, u);
    EXPECT_LE(k[s], u);
    EXPECT_LT(k[s], k[s + 1]);
    if (u < 1.0) {
      EXPECT_LT(u, k[s + 1]);
    }
  }
}

TEST(KnotVector, BasisIsAPartitionOfUnityWithExactDerivatives) {
  test::Rng rng(7);
  for (int degree = 1; degree <= 7; ++degree) {
    const std::vector<double> k = test::random_knots(rng, degree, degree + 9, degree);
    const int n = static_cast<int>(k.size()) - degree - 1;
    for (int s = 0; s <= 200; ++s) {
      const double u = s / 200.0;
      const int span = find_span(k, degree, u);
      double n0[kMaxDegree + 1];
      basis_functions(k, span, degree, u, n0);
      double sum = 0.0;
      for (int j = 0; j <= degree; ++j) {
        EXPECT_GE(n0[j], -1e-15);
        sum += n0[j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      // Derivatives sum to zero and match a central difference of the same-span basis.
      double ders[4 * (kMaxDegree + 1)];
      basis_derivatives(k, span, degree, u, 3, ders);
      for (int j = 0; j <= degree; ++j) EXPECT_NEAR(ders[j], n0[j], 1e-14);
      double dsum = 0.0;
      for (int j = 0; j <= degree; ++j) dsum += ders[(degree + 1) + j];
      EXPECT_NEAR(dsum, 0.0, 1e-10);
      // Central differences inside the span only (the basis is a polynomial there).
      const double h = 1e-6;
      const double lo = u - h;
      const double hi = u + h;
      if (lo < k[span] || hi > k[span + 1]) continue;
      double a[kMaxDegree + 1], b[kMaxDegree + 1];
      basis_functions(k, span, degree, lo, a);
      basis_functions(k, span, degree, hi, b);
      for (int j = 0; j <= degree; ++j) {
        const double fd = (b[j] - a[j]) / (hi - lo);
        EXPECT_NEAR(ders[(degree + 1) + j], fd, 1e-4 * (1 + std::abs(fd))) << "degree " << degree << " u " << u;
      }
    }
    (void)n;
  }
}

TEST(KnotVector, MultiplicityAndBreaks) {
  const std::vector<double> k{0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1};
  EXPECT_EQ(multiplicity(k, 0.5), 2);
  EXPECT_EQ(multiplicity(k, 0.0), 3);
  EXPECT_EQ(multiplicity(k, 0.3), 0);
  EXPECT_EQ(interior_breaks(k, 2), (std::vector<double>{0.25, 0.5, 0.75}));
  EXPECT_TRUE(is_clamped(k, 2));
  EXPECT_FALSE(is_clamped(k, 3));
}

}  // namespace
}  // namespace brep::geom
