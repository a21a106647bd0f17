#include "hss/parameter_rect.hpp"

#include <fmt/format.h>

namespace brep::hss {

std::string ParameterRect::to_string() const { return fmt::format("[{}, {}] x [{}, {}]", u0, u1, v0, v1); }

}  // namespace brep::hss
