#pragma once
// The one error type thrown at the engine's API boundaries. Hot loops return status values
// instead; only the boundary turns a failure into an Error, whose message names the input
// (file, face, entity, argument) and the rule it broke.

#include <stdexcept>
#include <string>
#include <string_view>

namespace brep {

enum class ErrorCode {
  kInvalidArgument,  // an argument outside its documented range
  kInvalidKnots,     // a knot vector that breaks a rule (order, multiplicity, count)
  kInvalidWeights,   // a rational weight that is not finite and positive
  kInvalidControlPoints,  // wrong count or non-finite coordinates
  kNotConverged,     // an iteration that ran out of its bound
  kSingular,         // a linear system without a unique solution
  kIo,               // a file that cannot be read or written
  kUnsupported,      // input the engine recognises but cannot handle
};

std::string_view to_string(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace brep
