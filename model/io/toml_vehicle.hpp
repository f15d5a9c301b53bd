// Reader for TunnelLab's own vehicle file (TOML): [vehicle], [panels], optional [placement],
// [flow].
#pragma once

#include <string>
#include <string_view>

#include "model/geometry/vehicle.hpp"

namespace tl::model {

// The schema (docs/geometry.md has the full text):
//   [vehicle] name, units = "m"|"ft"|"in", shape = "spheroid"|"capped-cylinder"|"offsets",
//             length, diameter (spheroid, capped-cylinder); x, r, bow_slope, stern_slope
//             (offsets; "vertical", "zero", "natural", "extrapolated" or degrees),
//             section = "circular"|"elliptic", axis_ratio (a/b, a vertical), pivot = [x, y, z],
//             description (free text)
//   [panels]    around = NT, along = NX
//   [placement] height (wall below the axis, in `units`) or gap_over_d; pitch (degrees)
//   [flow]      speed (`units` per second, along +x as the thesis's VX), density,
//               density_units = "kg/m3"|"slug/ft3" (default kg/m3 for metres, else slug/ft3)
// Unknown keys and tables are errors naming the key and its line (a typo is never ignored).
Vehicle parse_toml_vehicle(std::string_view text, const std::string& file_name);
Vehicle read_toml_vehicle(const std::string& path);

}  // namespace tl::model
