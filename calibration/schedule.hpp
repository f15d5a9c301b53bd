// The calibration schedule (TOML): sequences of weights pulled along a direction at a lever arm.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "calibration/load_case.hpp"

namespace tl::calibration {

// One row of Table 5.2: weights hung on a line pulling along `direction` at the point `arm`
// (the lever arm r from the dynamometer centre), both on dynamometer axes.
struct Sequence {
  std::string name;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit vector of the pull
  Eigen::Vector3d arm = Eigen::Vector3d::Zero();         // r, schedule length unit
  std::vector<double> weights;                           // schedule force unit, > 0
  std::vector<Load6> readings;  // recorded volts, one per weight, or empty before acquisition
};

struct Schedule {
  LoadUnits units;
  std::vector<Sequence> sequences;

  // The number of load cases: the total number of weights.
  std::size_t case_count() const;
  // True when every sequence carries one reading per weight.
  bool has_readings() const;
};

// f = (F, r × F) with F = w·d: the load one weight of a sequence applies at the centre.
Load6 applied_load(const Sequence& sequence, double weight);

// Every case of the schedule in order (sequence by sequence, weight by weight), named
// "<sequence> <weight> <unit>", with zero readings to be filled in by the acquisition.
LoadCases planned_cases(const Schedule& schedule);

// Pairs the planned cases with the readings taken for them, in the same order.
// Throws tl::InputError when the counts differ.
LoadCases cases_with_readings(const Schedule& schedule, const std::vector<Load6>& readings);

// The schedule's cases with the readings its sequences carry. Throws tl::InputError naming the
// first sequence without a full set of readings.
LoadCases recorded_cases(const Schedule& schedule);

// TOML form (see examples/calibration/table-5.2.toml and docs/calibration.md):
//   [units]
//   force = "lb"
//   length = "in"
//   [[sequence]]
//   name = "1"
//   direction = [1, 0, 0]     # normalised on reading; must not be zero
//   arm = [0, 0, 10]
//   weights = [5, 10, 15]
//   readings = [[l1, .., l6], ...]   # optional, one row per weight
// Bad input throws tl::InputError with the file, line and field. A unit the file does not
// state is `unstated`'s: the lab's units (lab_load_units), lb and in by default.
Schedule parse_schedule(std::string_view toml_text, const std::string& file_name = "<schedule>",
                        const LoadUnits& unstated = {});
Schedule load_schedule(const std::filesystem::path& path, const LoadUnits& unstated = {});

}  // namespace tl::calibration
