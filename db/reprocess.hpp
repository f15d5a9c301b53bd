// The storage side of reprocessing: a run's points with their raw scans, zero points and inputs.
#pragma once

#include <optional>
#include <vector>

#include "db/records.hpp"

namespace tl::db {

// Per-channel statistics recomputed from the raw counts (not the stored means), in volts:
// volts = offset + gain * count; std is the sample standard deviation (n − 1), sem = std/√n_eff
// with n_eff the effective number of samples from the scans' autocorrelation
// (common/effective_samples.hpp, as daq::summarize does for a point just taken).
struct ChannelStatistics {
  std::vector<double> mean_v, std_v, sem_v, n_eff;
};
ChannelStatistics channel_statistics(const RawScans& raw);  // throws tl::StorageError if empty

// One point to reduce again, with the zero reading to subtract (the nearest opening zero point
// before it in the run; none when the run has no earlier zero point), the reduction it has now,
// and the zero reading that closed that zero (none when the run stopped before it was taken).
struct ReprocessPoint {
  PointRecord point;  // with raw counts
  std::optional<PointRecord> zero;
  std::optional<ReductionRecord> current;
  std::optional<PointRecord> closing_zero;
};

// Everything a reprocessing needs, read in one snapshot: the run, its vehicle, the calibration
// and fits to use, and each measurement point of the run.
struct ReprocessPlan {
  RunRecord run;
  VehicleRecord vehicle;
  CalibrationRecord calibration;
  std::vector<CorrectionFitRecord> fits;
  std::vector<ReprocessPoint> points;  // kind == measurement, sequence order
};

}  // namespace tl::db
