// The water tunnel and its balance as a session sees them: fluid, shaft, manometer, speed, mock.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "calibration/corrections.hpp"
#include "calibration/dynamometer.hpp"
#include "calibration/uncertainty_budget.hpp"
#include "common/toml_table.hpp"
#include "common/tunnel_speed.hpp"
#include "common/units.hpp"
#include "daq/mock_tunnel.hpp"
#include "common/rig_defaults.hpp"

namespace tl::session {

// Everything about the rig that the reduction and the mock tunnel must agree on. SI inside.
struct RigConfig {
  double water_density = rig_defaults::kWaterDensity;  // kg/m³
  double shaft_radius = rig_defaults::kShaftRadius;    // m
  double dynamometer_depth = 0.15;      // m: wall to dynamometer centre along the shaft
  // The dynamometer's axes written in wall axes (columns), from `dynamometer_axes`, and its
  // centre's offset (x, y) from the shaft axis, from `dynamometer_offset`.
  Eigen::Matrix3d dynamometer_rotation = calibration::DynamometerFrame::default_rotation();
  Eigen::Vector2d dynamometer_offset = Eigen::Vector2d::Zero();  // m
  calibration::Manometer manometer;   // water, inches by default
  std::string manometer_unit = "in";  // the name of manometer.height_unit
  double manometer_rest = 30.0;       // h0 of a still tunnel, manometer units (mock only)
  double manometer_sigma = 0.05;      // standard uncertainty of one reading, manometer units
  std::optional<TunnelSpeedCalibration> tunnel;  // RPM -> U
  double speed_sigma = 0.01;  // relative standard uncertainty of a speed given directly
  double rpm_sigma = 2.0;     // standard uncertainty of an RPM reading
  // The lab's units (speed_unit, force_unit, moment_unit, length_unit): how the rig file and
  // the scripts and schedules that use it are written (file_units), and how every view shows
  // speeds, loads and lengths (units: the same unless a command's options override them).
  units::LabUnits file_units;
  units::LabUnits units;
  // `zero_drift_warning`: the fraction of a load cell's largest signal beyond which the drift a
  // closing zero reading measures is warned of (session/zero_drift.hpp).
  double zero_drift_warning = rig_defaults::kZeroDriftWarning;
  // [rig.uncertainty]: the Type B standard uncertainties of the budget (docs/uncertainty.md).
  calibration::TypeBUncertainties uncertainty = default_uncertainty();

  calibration::DynamometerFrame frame(double wall_height) const {
    return calibration::DynamometerFrame::behind_wall(wall_height, dynamometer_depth,
                                                      dynamometer_rotation, dynamometer_offset);
  }
  static calibration::TypeBUncertainties default_uncertainty();
};

// The mock tunnel's settings: the simulated rig (noise, offsets, its own "true" calibration,
// shaft radius, dynamometer axes and speed error, none of them copied from the rig the
// reduction assumes) and the viscous cross-flow term it adds to the potential-flow loads.
struct MockSettings {
  daq::MockConfig config;
  double crossflow_drag = 1.2;      // C_dc of a circular cylinder in cross-flow (sub-critical)
  double separation_station = 0.4;  // fraction of L from the bow where cross-flow separates
};

// Reads a [rig] table (and its optional [rig.mock] sub-table) of a session script or rig file;
// absent keys keep the defaults above. Lengths in `length_unit` (default "in"), speeds in
// `speed_unit` (default "ft/s").
RigConfig parse_rig(TomlTable table);
// A rig file (a [rig] table and its [rig.mock]), e.g. examples/rig.toml; an unreadable file or
// one without [rig] is an InputError naming it.
struct RigFile {
  RigConfig rig;
  MockSettings mock;
};
RigFile load_rig_file(const std::filesystem::path& path);
MockSettings parse_mock(std::optional<TomlTable> table, const RigConfig& rig);

// The mock's device settings with what it shares with the rig as a fact rather than a model:
// the water and the manometer's fluid and reading noise. Its shaft, axes and speed error stay
// its own (MockSettings), so an error in the rig file is not cancelled by the same in the mock.
daq::MockConfig consistent_mock_config(const MockSettings& mock, const RigConfig& rig);

}  // namespace tl::session
