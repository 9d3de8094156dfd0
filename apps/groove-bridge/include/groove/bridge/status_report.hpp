#pragma once
// The hal/status report moved to hal/driver with the bridge loop (Step 13):
// groove/driver/status_report.hpp. Kept under its old name for the code that still includes it.

#include "groove/driver/status_report.hpp"

namespace groove::bridge {

using driver::StatusReporter;
using driver::to_string;

}  // namespace groove::bridge
