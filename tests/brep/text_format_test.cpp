#include "brep/text_format.hpp"

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "brep/validity.hpp"

namespace brep {
namespace {

using geom::Vec3;

Model sample_model() {
  Model m;
  m.solids.push_back(make_sphere(1.5, Placement{Vec3(1, 2, 3), Vec3(0, 1, 1), Vec3(1, 0, 0)}));
  m.solids.push_back(make_cylinder(0.5, 2.0));
  m.solids.push_back(make_blob(1.0, 0.25, 3));
  return m;
}

TEST(TextFormat, RoundTripIsExact) {
  const Model m = sample_model();
  std::stringstream text;
  write_text(text, m);
  const Model back = read_text(text, "memory", 1e-7);
  ASSERT_EQ(back.solids.size(), m.solids.size());
  for (std::size_t i = 0; i < m.solids.size(); ++i) {
    const Solid& a = m.solids[i];
    const Solid& b = back.solids[i];
    ASSERT_EQ(a.patches().size(), b.patches().size());
    ASSERT_EQ(a.edges().size(), b.edges().size());
    for (std::size_t p = 0; p < a.patches().size(); ++p) {
      EXPECT_EQ(a.patches()[p].surface.homogeneous_points(), b.patches()[p].surface.homogeneous_points());
      EXPECT_EQ(a.patches()[p].surface.knots_u(), b.patches()[p].surface.knots_u());
      EXPECT_EQ(a.patches()[p].reversed, b.patches()[p].reversed);
    }
    for (std::size_t e = 0; e < a.edges().size(); ++e) EXPECT_EQ(a.edges()[e].uses, b.edges()[e].uses);
    EXPECT_TRUE(check(b).empty());
    EXPECT_EQ(mass_properties(a).volume, mass_properties(b).volume);
  }
  // Writing what was read gives the same text.
  std::stringstream again;
  write_text(again, back);
  EXPECT_EQ(again.str(), text.str());
}

void expect_read_error(const std::string& text, const std::string& fragment) {
  std::stringstream in(text);
  try {
    read_text(in, "bad.btx", 1e-7);
    FAIL() << "no error for: " << text.substr(0, 60);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.btx:", 0), 0u) << e.what();
  }
}

TEST(TextFormat, BadInputNamesTheLineAndTheProblem) {
  std::stringstream text;
  write_text(text, sample_model());
  const std::string good = text.str();
  expect_read_error("", "unexpected end of file");
  expect_read_error("hello", "expected 'btx'");
  expect_read_error("btx 7\n", "version 7 is not supported");
  expect_read_error(good.substr(0, good.size() / 2), "");
  expect_read_error("btx 1\nmodel 99999999999 0\n", "solid count");
  expect_read_error(good + "trailing", "unexpected text after the model");
  // A weight made negative: the surface's own validation speaks, with the line.
  std::string bad = good;
  const auto at = bad.find("\n1 0 0 1\n");
  if (at != std::string::npos) {
    bad.replace(at, 9, "\n1 0 0 -1\n");
    expect_read_error(bad, "weight");
  }
  std::string nan = good;
  nan.replace(nan.find("patch 0"), 7, "patch x");
  expect_read_error(nan, "reversed flag 'x'");
}

TEST(TextFormat, SavingIsAtomic) {
  const std::string path = ::testing::TempDir() + "/model.btx";
  save_text(path, sample_model());
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_EQ(load_text(path, 1e-7).solids.size(), 3u);
  EXPECT_THROW(save_text("/nonexistent-directory/x.btx", sample_model()), Error);
  EXPECT_THROW(load_text("/nonexistent-directory/x.btx", 1e-7), Error);
}

}  // namespace
}  // namespace brep
