// Loads a vehicle from either kind of file, chosen by its extension (.inp or .toml).
#pragma once

#include <string>

#include "model/io/inp_reader.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model {

// ".inp" (any case) is the thesis's format, read with `inp_units`; anything else is TOML.
Vehicle load_vehicle(const std::string& path, const InpUnits& inp_units = {});

}  // namespace tl::model
