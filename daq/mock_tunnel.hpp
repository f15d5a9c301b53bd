// The mock tunnel: a simulated water tunnel, dynamometer and 12-bit board behind the Device
// interface.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <random>

#include <Eigen/Core>

#include "common/load.hpp"
#include "common/tunnel_speed.hpp"
#include "daq/device.hpp"
#include "common/rig_defaults.hpp"

namespace tl::daq {

// What the person at the tunnel has set up. Loads are in dynamometer (balance) axes at the
// dynamometer centre, SI (N, N·m).
struct TunnelState {
  bool running = false;    // tunnel on; when off the water is still whatever speed_mps says
  double speed_mps = 0.0;  // test-section speed U while running
  double height_m = 0.0;   // wall-to-axis height of the model
  double pitch_rad = 0.0;  // pitch angle θ (> 0 turns the bow away from the wall)
  Load6 hung_load = Load6::Zero();  // calibration weights hung on the arm, applied at the balance

  double effective_speed() const { return running ? speed_mps : 0.0; }  // as indicated
};

// The hydrodynamic load on the model, injected by the caller (the application turns the BIEM
// prediction into balance axes; a test injects a constant). Dynamometer axes, SI.
using LoadFunction = std::function<Load6(const TunnelState&)>;

// Faults a test or a demo can inject.
struct MockFaults {
  std::optional<std::size_t> vanish_after_scans;  // DeviceGone after this many scans since open()
  bool stays_gone = false;  // after vanishing, open() fails too (unplugged, not a glitch)
  std::optional<std::size_t> stuck_channel;       // position in the scan list that reads a constant
  double stuck_volts = 1.234;                     // ... this one (quantized)
  std::optional<std::size_t> saturated_channel;   // position whose input is beyond full scale
  bool absent = false;                            // open() fails with NoDevice
};

// Everything the mock adds to the true load, as the real rig does. Defaults are plausible for the
// MIT tunnel and the thesis's dynamometer; every test that checks numbers sets what it relies on.
struct MockConfig {
  std::uint64_t seed = 1;  // same seed, same calls -> same points, bit for bit

  // Board.
  unsigned n_channels = 8;  // six load cells on 0-5, two spare inputs that read noise
  int bits = 12;            // maxdata = 2^bits - 1
  std::vector<RangeInfo> ranges{{-10.0, 10.0, "V"}, {-5.0, 5.0, "V"}, {-1.0, 1.0, "V"}};
  double max_rate_hz = 100000.0;      // scans per second the board accepts
  double convert_interval_s = 10e-6;  // time between the channels of one scan (multiplexer)
  bool realtime =
      false;  // pace acquisition at the scan rate (the GUI's live view); else as fast as it goes

  // Balance: the loads become volts through v = C_true⁻¹ f + zero_offset_v (+ drift, hum, noise).
  Matrix6 c_true = default_c_true();  // N/V and N·m/V, loads = C_true · volts
  Load6 zero_offset_v = (Load6() << 0.12, -0.08, 0.05, 0.21, -0.15, 0.03).finished();
  Load6 noise_v = Load6::Constant(2e-3);        // Gaussian σ per load-cell channel
  double spare_noise_v = 2e-3;                  // σ on the spare channels (which read 0 V)
  Load6 drift_v_per_s = Load6::Constant(2e-6);  // slow linear drift, in simulated time
  double hum_v = 1e-3;   // mains-hum amplitude on every channel (random phase per channel)
  double hum_hz = 60.0;  // 50 or 60; sampled at the scan rate it aliases (60 Hz at 100 Hz -> 40 Hz)

  // The mock's own physical truth, written here and never copied from the rig file the
  // reduction reads, so that an error in that file shows up instead of cancelling.
  // Shaft pressure: ΔP = −k_p·½ρU² at the end of the mounting shaft, whose end face (radius r)
  // faces +z (wall axes) into the model's cavity: the balance carries F = −ΔP·π r² along wall +z
  // (thesis §5.10, eq 5.9). The manometer reads h − h0 = ΔP/(ρ_m g).
  double water_density = rig_defaults::kWaterDensity;  // ρ, kg/m³
  double pressure_coefficient = 0.79;  // k_p: thesis, 24 ft/s gives h − h0 ≈ −85 in of water
  double shaft_radius_m = rig_defaults::kShaftRadius;  // the 1-1/2 in shaft of §5.6
  // The dynamometer's axes as columns in wall axes (v_wall = R·v_dyn): x upstream, y to port,
  // z along the shaft away from the wall (§5.7), a rotation by π about z.
  Eigen::Matrix3d dynamometer_axes = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  // The water's true speed is the indicated one (what the session sets) times 1 + this.
  double speed_error_relative = 0.0;
  double manometer_density = rig_defaults::kManometerFluidDensity;  // ρ_m
  double manometer_noise_m = 1e-3;   // σ of one manometer reading

  // Window deflection (thesis §5.12): a U² + b U + c added to Fz, U the effective speed.
  double window_a = -0.02;  // N/(m/s)²
  double window_b = 0.0;    // N/(m/s)
  double window_c = 0.0;    // N

  // The pump RPM -> water speed line set_rpm() runs the tunnel by; a made-up default:
  // 730 rpm gives 7.3 m/s (24 ft/s).
  TunnelSpeedCalibration speed_calibration{0.01, 0.0};
  MockFaults faults;

  static Matrix6 default_c_true();
  // The water's true speed in a state (the indicated speed with the simulated error).
  double true_speed(const TunnelState& state) const {
    return state.effective_speed() * (1.0 + speed_error_relative);
  }
};

// The simulated tunnel. Its clock is simulated: acquiring 60 s of scans takes as long as the
// arithmetic (unless config.realtime). The state is read once at the start of each point. Its
// drift and its points' start times follow that clock, which runs only while it acquires (and
// in advance()): the time an operator spends at a prompt of an interactive mock adds to the
// points' times but not to the drift.
class MockTunnel : public Device {
 public:
  explicit MockTunnel(MockConfig config = {}, LoadFunction load = {});

  void open() override;
  void close() override;
  bool is_open() const override { return open_; }
  DeviceInfo info() override;
  void configure(const AcquisitionConfig& config) override;
  const AcquisitionConfig& config() const override { return acq_; }
  Point acquire(std::stop_token stop = {}, const ProgressCallback& progress = {}) override;

  // Tunnel controls (safe to call from another thread than the acquiring one).
  void set_state(const TunnelState& state);
  // Runs the tunnel at a pump RPM (speed through config.speed_calibration); 0 stops it.
  void set_rpm(double rpm);
  TunnelState state() const;
  void set_load_function(LoadFunction load);
  void set_faults(const MockFaults& faults);

  // The true load at the balance for a state: injected load + hung weights + shaft-pressure
  // force + window deflection. What an ideal, noiseless calibrated balance would read.
  Load6 balance_load(const TunnelState& state) const;
  // ΔP at the shaft end for a state (Pa, negative when the tunnel runs).
  double shaft_pressure_pa(const TunnelState& state) const;
  // One manometer reading h − h0 (m), with its reading noise; deterministic for the seed.
  double read_manometer_m();

  // Simulated time (s) since construction; acquisition advances it, so does advance().
  double time_s() const { return time_s_; }
  void advance(double seconds);

  const MockConfig& mock_config() const { return cfg_; }
  std::uint32_t maxdata() const { return maxdata_; }

 private:
  double gaussian();
  MockConfig cfg_;
  LoadFunction load_;
  AcquisitionConfig acq_;
  mutable std::mutex mutex_;  // guards state_, load_, cfg_.faults
  TunnelState state_;
  bool open_ = false;
  std::size_t scans_since_open_ = 0;
  bool unplugged_ = false;  // vanished with faults.stays_gone
  double time_s_ = 0.0;
  // The wall-clock time of time_s_ = 0, moved on while the mock is idle (Point::started).
  std::chrono::system_clock::time_point epoch_{};
  std::uint32_t maxdata_;
  std::vector<double> hum_phase_;
  std::mt19937_64 noise_rng_;
  std::mt19937_64 manometer_rng_;
};

}  // namespace tl::daq
