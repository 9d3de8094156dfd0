#pragma once
// The drivers an executable can run, by name: `groove-bridge --driver NAME` looks NAME up here.
// Each entry makes a RobotDriver (unconfigured) from the executable's loaded configuration
// (`Context`: groove-bridge's bridge::LoadedBridge). A new driver is one add() in the
// executable's list (apps/groove-bridge/src/drivers.cpp); the bridge loop and the shell do not
// change. Set-up code only (allocates, throws).

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "groove/driver/robot_driver.hpp"

namespace groove::driver {

template <class Context>
class DriverRegistry {
 public:
  using Factory = std::function<std::unique_ptr<RobotDriver>(const Context&)>;
  struct Entry {
    std::string name;
    std::string description;  // one line, for --help and the unknown-name error
    Factory make;
  };

  // Throws std::invalid_argument for an empty or a repeated name, or no factory.
  DriverRegistry& add(std::string name, std::string description, Factory make) {
    if (name.empty()) throw std::invalid_argument("DriverRegistry: a driver needs a name");
    if (find(name) != nullptr) throw std::invalid_argument("DriverRegistry: driver '" + name + "' added twice");
    if (!make) throw std::invalid_argument("DriverRegistry: driver '" + name + "' has no factory");
    entries_.push_back({std::move(name), std::move(description), std::move(make)});
    return *this;
  }

  const Entry* find(std::string_view name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }

  // "'sim' (the simulated plant), 'other' (...)"
  std::string known() const {
    std::string text;
    for (const Entry& entry : entries_) {
      if (!text.empty()) text += ", ";
      text += "'" + entry.name + "'";
      if (!entry.description.empty()) text += " (" + entry.description + ")";
    }
    return text.empty() ? "none" : text;
  }

  // The driver called `name`, made from `context`. Throws std::invalid_argument naming the
  // unknown name and the known drivers; whatever the factory throws passes through.
  std::unique_ptr<RobotDriver> make(std::string_view name, const Context& context) const {
    const Entry* entry = find(name);
    if (entry == nullptr) {
      throw std::invalid_argument("unknown driver '" + std::string(name) + "'; the known drivers are " + known());
    }
    std::unique_ptr<RobotDriver> driver = entry->make(context);
    if (!driver) throw std::invalid_argument("driver '" + entry->name + "': its factory made nothing");
    return driver;
  }

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace groove::driver
