// One calibration load case (six load-cell readings and the load applied) and the lab's load units.
#pragma once

#include <string>
#include <vector>

#include "common/load.hpp"
#include "common/units.hpp"

namespace tl::calibration {

// The units a calibration's applied loads are written in. C then has units force/V (rows Fx..Fz)
// and force·length/V (rows Mx..Mz); everything downstream of the file works in SI.
struct LoadUnits {
  std::string force = "lb";   // "lb" or "N"
  std::string length = "in";  // "in", "ft", "m", "mm", "cm"

  // Factors that turn a value in these units into SI: N per force unit, m per length unit.
  double force_to_si() const;
  double length_to_si() const;
  // Per component of a Load6: force_to_si for Fx..Fz, force_to_si·length_to_si for Mx..Mz.
  Load6 load_to_si() const;
  // "lb" / "lb·in": the unit of one component (0..5), for reports.
  std::string component_unit(int component) const;
};

// Throws tl::InputError naming `field` when the unit names are not known.
LoadUnits make_load_units(const std::string& force, const std::string& length,
                          const std::string& file = {}, int line = 0);

// The lab's force and moment units as a calibration writes them (a force and a length), for
// the files that do not state their own. A moment unit that is not the force unit times a
// length (N with lbf·in) is refused: the file must then be written in one system.
LoadUnits lab_load_units(const units::LabUnits& lab);

struct LoadCase {
  std::string name;                // the case label ("3b", "Fx@arm2 20 lb")
  Load6 readings = Load6::Zero();  // zero-corrected load-cell outputs l1..l6, volts
  Load6 applied = Load6::Zero();   // f = (Fx, Fy, Fz, Mx, My, Mz) on dynamometer axes, file units
};

using LoadCases = std::vector<LoadCase>;

}  // namespace tl::calibration
