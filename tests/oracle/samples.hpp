#pragma once
// OCCT's sample data (Debian's occt-misc), shared by the oracle tests.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "brep/solid.hpp"

namespace brep::test {

inline const std::string kSampleData = "/usr/share/opencascade/data/";

// Files whose import is known to disagree with OCCT, with the reason; each is its own work.
const std::map<std::string, std::string>& known_bad_samples();

// "step/screw.step", ...: every STEP, IGES and BREP file under kSampleData, sorted.
std::vector<std::string> sample_files();

// A sample imported for a test, or why the test skips it (a known disagreement, or a file the
// importer refuses: the import test judges those).
struct SampleModel {
  std::optional<Model> model;
  std::string skip_reason;
};
SampleModel load_sample(const std::string& sample);

// A sample's name as a GoogleTest parameter name.
std::string test_name(const std::string& sample);

}  // namespace brep::test
