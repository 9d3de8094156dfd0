#pragma once
// Terrain files. Schema (lengths in m, angles in degrees, μ dimensionless; see components/terrain/README.md
// for examples):
//
//   surfaces:                        # required, a non-empty list; the terrain is their union
//     - type: flat                   # horizontal ground
//       name: ground                 # optional, unique; default "<type>_<index>"
//       height: 0.0                  # optional, default 0
//       mu: 0.8                      # required, >= 0
//       bounds: {x: [min, max], y: [min, max], z: [min, max]}   # optional, any subset of axes
//     - type: incline                # plane rising at angle_deg towards uphill_azimuth_deg
//       angle_deg: 30                # required, [0, 90)
//       uphill_azimuth_deg: 0        # optional, default 0 (rises towards +x), from +x towards +y
//       point: [0, 0, 0]             # optional point on the plane, default the origin
//       mu: 0.7
//       bounds: ...                  # optional
//     - type: plane                  # any plane
//       point: [0, 0, 0]             # required
//       normal: [0, 0, 1]            # required, out of the solid; normalised on load
//       mu: 0.5
//       bounds: ...                  # optional
//     - type: vgroove                # V-groove along +x (see VGrooveSpec)
//       length: 2.5                  # required, > 0
//       start_x: 0.0                 # optional, default 0
//       centre_y: 0.0                # optional, default 0
//       bottom_height: 0.0           # optional, default 0
//       bottom_width: 0.3            # required, >= 0 (0: sharp V, no bottom surface)
//       bottom_mu: 0.7               # required if bottom_width > 0
//       wall_height: 0.6             # required, > 0, vertical, above the bottom
//       left_wall:  {angle_deg: 50, mu: 0.7}   # required; the wall on the +y side, (0, 90)
//       right_wall: {angle_deg: 50, mu: 0.7}   # required
//
// Unknown keys are errors (they are usually typos). Every error is a config::ConfigError (a
// std::runtime_error) in the one format of groove's files (groove/config/yaml_reader.hpp): file,
// line, key path, value and why, e.g.
// "bad.yaml:5: key 'surfaces[2].left_wall.angle_deg': value 95 is outside (0, 90)".

#include <string>
#include <string_view>

#include "groove/terrain/terrain.hpp"

namespace groove::terrain {

// What a scenario may change in a file's V-grooves without another file: every wall of every
// vgroove surface gets this angle / μ (0: as in the file). Angle in [0, 90), μ >= 0.
struct WallOverrides {
  double angle_deg = 0.0;
  double mu = 0.0;
};

Terrain load_terrain_file(const std::string& path, const WallOverrides& walls = {});
// Same, from text; `source_name` stands for the file name in error messages.
Terrain parse_terrain_yaml(std::string_view text, std::string_view source_name, const WallOverrides& walls = {});

}  // namespace groove::terrain
