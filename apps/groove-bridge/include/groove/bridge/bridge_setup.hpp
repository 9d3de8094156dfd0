#pragma once
// What groove-bridge sets up between its parameter files and the bridge loop
// (hal/driver/include/groove/driver/bridge_loop.hpp): the drivers `--driver NAME` can name, the
// loop's parameters, the start-up log. No DDS here.

#include <string_view>

#include "groove/bridge/bridge_config.hpp"
#include "groove/driver/bridge_loop.hpp"
#include "groove/driver/driver_registry.hpp"

namespace groove::bridge {

// The drivers groove-bridge runs, each made (unconfigured) from the loaded parameters:
//   sim   the SUNDIALS plant of hal/sim (sim::SimDriver, a driver::SimulatedDriver)
// A new driver is one entry in src/bridge_setup.cpp; the loop and main.cpp do not change.
const driver::DriverRegistry<LoadedBridge>& drivers();

// The loop's parameters: bridge.* of `config`, its safety config, the clock and --duration-s.
driver::BridgeLoopConfig loop_config(const BridgeConfig& config, driver::ClockMode clock, double duration_s);

// The start-up log: every value read, then the driver, clock, rate, start pose and safety ticks.
void log_start(const LoadedBridge& loaded, std::string_view driver_name, driver::ClockMode clock);

}  // namespace groove::bridge
