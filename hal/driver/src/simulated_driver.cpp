#include "groove/driver/simulated_driver.hpp"

namespace groove::driver {

std::string_view to_string(DisturbanceStatus status) {
  switch (status) {
    case DisturbanceStatus::kOk: return "ok";
    case DisturbanceStatus::kUnknownBody: return "no link of that name";
    case DisturbanceStatus::kInvalid: return "non-finite value or duration <= 0";
    case DisturbanceStatus::kTooMany: return "too many active disturbances";
  }
  return "unknown";
}

}  // namespace groove::driver
