#pragma once
// The models several benchmarks share: a solid as a model, and the main job's Boolean result.

#include <optional>
#include <string>

#include <fmt/format.h>

#include "boolean/boolean.hpp"
#include "brep/text_format.hpp"

namespace brep::bench {

inline Model single(Solid s) {
  Model m;
  m.solids.push_back(std::move(s));
  return m;
}

// The demo's drilled blob (examples/data/blob.btx minus drill.btx under the repository root),
// or nothing, with a line saying why, when the data is not there.
inline std::optional<Model> demo_result(const std::string& root) {
  try {
    const Model blob = load_text(root + "/examples/data/blob.btx", 1e-7);
    const Model drill = load_text(root + "/examples/data/drill.btx", 1e-7);
    return boolean::combine(boolean::Operation::kDifference, blob, drill);
  } catch (const std::exception& e) {
    fmt::print("demo data not found under {} ({}); pass the repository root as the first argument\n", root, e.what());
    return std::nullopt;
  }
}

}  // namespace brep::bench
