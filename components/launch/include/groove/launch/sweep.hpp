#pragma once
// A sweep (deploy/sweeps/*.yaml, run by groove-sweep): one launch file run over a grid of --set
// values, the cartesian product of named axes, plus single cases. Parsed and validated up front
// with the error format of every groove file ("FILE[:LINE]: key 'KEY': WHY", groove::config), so a
// bad sweep fails before anything starts. apps/groove-sweep/README.md documents the format; in short:
//
//   sweep:
//     name: vgroove-terrain               # required, [a-z0-9_-]
//     launch: ../launch/vgroove.yaml      # required, relative to the sweep file
//     without: [recorder, report]         # optional: groove-launch --without for every cell
//     set: ["scenario.distance_m=1.0"]    # optional: key=value for every cell
//     domains: [100, 199]                 # optional: the DDS domains the cells use (first, last)
//     axes:                               # optional: the grid, the first axis slowest
//       - key: sim.wall_angle_deg
//         values: [40, 42.5, 45]          # scalars, or flat lists ([0.05, 0, 0]) for list keys
//     cases:                              # optional: single cells, each a list of key=value
//       - ["sim.wall_angle_deg=50", "sim.wall_mu=0.7"]
//
// A cell's --set list is the sweep's `set`, then its axis values (or its case's entries): later
// entries win, so a cell may override a common setting.

#include <cstddef>
#include <string>
#include <vector>

#include "groove/launch/launch_description.hpp"

namespace groove::launch {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // each as --set writes it: "42.5", "[0.05, 0, 0]"
};

// The DDS domains of a sweep's runs, first..last inclusive.
struct DomainRange {
  int first = 100;
  int last = 199;
  int count() const { return last - first + 1; }
};

struct SweepDescription {
  std::string source;        // the sweep file
  std::string directory;     // its folder
  std::string name;
  std::string launch_file;   // absolute
  std::vector<std::string> without;
  std::vector<std::string> set;
  DomainRange domains;
  std::vector<SweepAxis> axes;
  std::vector<std::vector<std::string>> cases;
};

struct SweepCell {
  std::size_t index = 0;                 // grid cells first (row-major), then the cases in order
  std::string id;                        // "cell-007": the cell's folder name
  bool is_case = false;
  std::vector<std::string> axis_values;  // grid cell: one per axis; case: empty
  std::vector<std::string> assignments;  // the cell's own key=value (axis values or case entries)
  std::vector<std::string> set;          // every --set of the cell's run: the sweep's, then its own
};

// Reads and validates a sweep file. Throws LaunchError.
SweepDescription load_sweep_file(const std::string& path);
SweepDescription parse_sweep_text(const std::string& yaml_text, const std::string& source,
                                  const std::string& directory);

// The grid (every combination of axis values, the last axis fastest) and then the cases.
std::vector<SweepCell> expand(const SweepDescription& sweep);

// The domain of a cell that starts while `in_use` are taken: first + index mod count, or the next
// free one after it (cells finish out of order). Throws LaunchError when every domain is taken.
int pick_domain(const DomainRange& domains, std::size_t index, const std::vector<int>& in_use);

}  // namespace groove::launch
