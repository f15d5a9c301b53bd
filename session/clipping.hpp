// When a run stops because its load cells clip, and what it tells the operator then.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/load.hpp"
#include "common/units.hpp"
#include "daq/point.hpp"

namespace tl::session {

// The clipped points of a run so far. A run whose most points clip stops: its numbers are not
// data, and the cause (a model too large for the balance, a speed too high, a conditioner's
// gain) does not go away by itself. Three points, not one, before it judges: a single clipped
// point is a knock on the rig, not a run out of range.
class ClipWatch {
 public:
  static constexpr int kPointsBeforeJudging = 3;

  void add(const daq::Point& point);
  int points() const { return points_; }
  int clipped() const { return clipped_; }
  bool most_clip() const { return points_ >= kPointsBeforeJudging && 2 * clipped_ > points_; }
  // "channel 2: 1500 of 3000 samples, channel 4: 3000 of 3000": the channels that clipped,
  // over every point so far.
  std::string channels_text() const;

 private:
  int points_ = 0;
  int clipped_ = 0;
  std::vector<std::size_t> clipped_samples_;  // per channel, over the points so far
  std::vector<std::size_t> samples_;
};

// What the run knows about why its cells clip: the largest load of each component the balance
// was calibrated with, and the load the prediction puts on it at the speed of the last point
// (both SI, dynamometer-sized components: Fx Fy Fz N, Mx My Mz N·m), and the model's size.
struct ClipContext {
  Load6 calibrated = Load6::Zero();
  Load6 predicted = Load6::Zero();
  std::string vehicle;
  double length_m = 0.0, diameter_m = 0.0;
  units::LabUnits units;  // how the reason shows loads and lengths (the rig's)
};

// The reason the run stops, in one paragraph: how many points clipped on which channels, the
// balance's calibrated range against the predicted load, and the model's size.
std::string clipping_stop_reason(const ClipWatch& watch, const ClipContext& context);

}  // namespace tl::session
