#include "base/error.hpp"

namespace brep {

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument: return "invalid argument";
    case ErrorCode::kInvalidKnots: return "invalid knot vector";
    case ErrorCode::kInvalidWeights: return "invalid weights";
    case ErrorCode::kInvalidControlPoints: return "invalid control points";
    case ErrorCode::kNotConverged: return "not converged";
    case ErrorCode::kSingular: return "singular system";
    case ErrorCode::kIo: return "input/output";
    case ErrorCode::kUnsupported: return "unsupported";
  }
  return "unknown";
}

Error::Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}

}  // namespace brep
