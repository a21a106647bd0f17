#include "tests/oracle/samples.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "base/error.hpp"
#include "io_step/import.hpp"

namespace brep::test {

const std::map<std::string, std::string>& known_bad_samples() {
  // None at present; entries name the file and the reason.
  static const std::map<std::string, std::string> known = {};
  return known;
}

std::vector<std::string> sample_files() {
  std::vector<std::string> out;
  for (const char* dir : {"step", "iges", "occ"}) {
    const std::filesystem::path p = kSampleData + dir;
    if (!std::filesystem::exists(p)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(p)) {
      if (io::is_exchange_format(entry.path().string())) {
        out.push_back(std::string(dir) + "/" + entry.path().filename().string());
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

SampleModel load_sample(const std::string& sample) {
  const auto known = known_bad_samples().find(sample);
  if (known != known_bad_samples().end()) return {std::nullopt, "known: " + known->second};
  try {
    return {io::import_model(kSampleData + sample), ""};
  } catch (const Error& e) {
    return {std::nullopt, std::string("not imported (see the import test): ") + e.what()};
  }
}

std::string test_name(const std::string& sample) {
  std::string n = sample;
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

}  // namespace brep::test
