// The mock tunnel: true loads plus what the rig adds, through C_true⁻¹, noise, hum and a 12-bit
// ADC.
#include "daq/mock_tunnel.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "common/error.hpp"
#include "common/units.hpp"

namespace tl::daq {

Matrix6 MockConfig::default_c_true() {
  // Shaped like the thesis's matrix (§5.7): Fx carried by cell 3, Fy by cells 1 and 2, Fz by
  // cells 4-6, each moment by a difference of cells; plus a few per cent of cross-talk so that
  // no test can pass by assuming C is diagonal. Columns are cells 1-6 (channels 0-5).
  Matrix6 c;
  // clang-format off
  c <<  0.0,   0.0,  60.0,  0.0,   0.0,   0.0,   // Fx  N/V
       40.0,  40.0,   0.0,  0.0,   0.0,   0.0,   // Fy
        0.0,   0.0,   0.0, 30.0,  30.0,  30.0,   // Fz
        0.0,   0.0,   0.0,  0.0,   3.0,  -3.0,   // Mx  N·m/V
        0.0,   0.0,   0.0,  4.0,  -2.0,  -2.0,   // My
        5.0,  -5.0,   0.0,  0.0,   0.0,   0.0;   // Mz
  // clang-format on
  for (int i = 0; i < 6; ++i) {
    const double scale = c.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < 6; ++j)
      if (c(i, j) == 0.0) c(i, j) = 0.02 * scale * std::sin(1.0 + i + 2.0 * j);
  }
  return c;
}

MockTunnel::MockTunnel(MockConfig config, LoadFunction load)
    : cfg_(std::move(config)),
      load_(std::move(load)),
      maxdata_(0),
      noise_rng_(cfg_.seed),
      manometer_rng_(cfg_.seed ^ 0x9e3779b97f4a7c15ULL) {
  if (cfg_.bits < 2 || cfg_.bits > 24)
    throw tl::InputError("", 0, "mock.bits",
                         "expected 2 to 24 bits, got " + std::to_string(cfg_.bits));
  if (cfg_.n_channels < 1 || cfg_.n_channels > 64)
    throw tl::InputError("", 0, "mock.n_channels", "expected 1 to 64 channels");
  if (cfg_.ranges.empty())
    throw tl::InputError("", 0, "mock.ranges", "at least one range is needed");
  for (const auto& r : cfg_.ranges)
    if (!(r.max > r.min)) throw tl::InputError("", 0, "mock.ranges", "each range needs max > min");
  if (!((cfg_.dynamometer_axes.transpose() * cfg_.dynamometer_axes - Eigen::Matrix3d::Identity())
            .norm() < 1e-9 &&
        cfg_.dynamometer_axes.determinant() > 0))
    throw tl::InputError("", 0, "mock.dynamometer_axes", "must be a proper rotation");
  if (!(cfg_.shaft_radius_m > 0)) throw tl::InputError("", 0, "mock.shaft_radius", "must be > 0");
  if (!(std::abs(cfg_.speed_error_relative) < 0.5))
    throw tl::InputError("", 0, "mock.speed_error_relative", "expected a fraction below 0.5");
  if (std::abs(cfg_.c_true.determinant()) < 1e-12)
    throw tl::InputError("", 0, "mock.c_true", "the true calibration matrix must be invertible");
  maxdata_ = (std::uint32_t{1} << cfg_.bits) - 1;
  // The hum's phase differs per channel (the cables run differently); fixed by the seed.
  std::mt19937_64 phase_rng(cfg_.seed ^ 0x51ed2701a3b4c5d6ULL);
  for (unsigned k = 0; k < cfg_.n_channels; ++k)
    hum_phase_.push_back(2.0 * std::numbers::pi * static_cast<double>(phase_rng() >> 11) *
                         0x1.0p-53);
}

void MockTunnel::open() {
  std::lock_guard lock(mutex_);
  if (cfg_.faults.absent)
    throw AcquisitionError(ErrorKind::NoDevice, "mock", "open", "the mock is set to be absent",
                           advice_for(ErrorKind::NoDevice, "mock"));
  if (unplugged_)
    throw AcquisitionError(ErrorKind::DeviceGone, "mock", "open",
                           "the mock board was unplugged (injected fault)",
                           advice_for(ErrorKind::DeviceGone, "mock"));
  if (!open_) scans_since_open_ = 0;
  open_ = true;
}

void MockTunnel::close() { open_ = false; }

DeviceInfo MockTunnel::info() {
  DeviceInfo info;
  info.name = "mock";
  info.driver = "mock";
  info.board = "mock tunnel (" + std::to_string(cfg_.bits) + "-bit, " +
               std::to_string(cfg_.n_channels) + " channels)";
  info.subdevice = 0;
  info.hardware_timed = true;
  for (unsigned k = 0; k < cfg_.n_channels; ++k)
    info.channels.push_back({k, maxdata_, cfg_.ranges});
  return info;
}

void MockTunnel::configure(const AcquisitionConfig& config) {
  const DeviceInfo inf = info();
  // The multiplexer needs convert_interval per channel: a scan must fit in one scan period.
  double max_rate = cfg_.max_rate_hz;
  if (cfg_.convert_interval_s > 0.0)
    max_rate = std::min(
        max_rate, 1.0 / (cfg_.convert_interval_s *
                         static_cast<double>(std::max<std::size_t>(1, config.channels.size()))));
  validate_config(config, inf, max_rate);
  acq_ = config;
}

void MockTunnel::set_state(const TunnelState& state) {
  std::lock_guard lock(mutex_);
  state_ = state;
}

void MockTunnel::set_rpm(double rpm) {
  std::lock_guard lock(mutex_);
  state_.running = rpm != 0.0;
  state_.speed_mps = cfg_.speed_calibration.speed(rpm);
}

TunnelState MockTunnel::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

void MockTunnel::set_load_function(LoadFunction load) {
  std::lock_guard lock(mutex_);
  load_ = std::move(load);
}

void MockTunnel::set_faults(const MockFaults& faults) {
  std::lock_guard lock(mutex_);
  cfg_.faults = faults;
}

double MockTunnel::shaft_pressure_pa(const TunnelState& state) const {
  const double u = cfg_.true_speed(state);
  return -cfg_.pressure_coefficient * 0.5 * cfg_.water_density * u * u;
}

Load6 MockTunnel::balance_load(const TunnelState& state) const {
  Load6 f = state.hung_load;
  if (load_) f += load_(state);
  const double area = std::numbers::pi * cfg_.shaft_radius_m * cfg_.shaft_radius_m;
  // On the shaft axis: a force along wall z, no moment about the dynamometer centre on it.
  const Eigen::Vector3d shaft_wall(0.0, 0.0, -shaft_pressure_pa(state) * area);
  f.head<3>() += cfg_.dynamometer_axes.transpose() * shaft_wall;
  const double u = cfg_.true_speed(state);
  f[2] += cfg_.window_a * u * u + cfg_.window_b * u + cfg_.window_c;
  return f;
}

double MockTunnel::read_manometer_m() {
  const TunnelState s = state();
  const double dh = shaft_pressure_pa(s) / (cfg_.manometer_density * tl::units::kGravity);
  // Box–Muller on a separate stream: reading the manometer never changes the points' noise.
  const double u1 = (static_cast<double>(manometer_rng_() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(manometer_rng_() >> 11) * 0x1.0p-53;
  const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return dh + cfg_.manometer_noise_m * g;
}

void MockTunnel::advance(double seconds) {
  if (seconds > 0.0) time_s_ += seconds;
}

// Box–Muller on mt19937_64 rather than std::normal_distribution, whose algorithm the standard
// leaves to each library: the same seed gives the same points with any compiler.
double MockTunnel::gaussian() {
  const double u1 = (static_cast<double>(noise_rng_() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(noise_rng_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Point MockTunnel::acquire(std::stop_token stop, const ProgressCallback& progress) {
  if (!open_) open();
  configure(acq_);  // the default configuration too must fit this mock (e.g. fewer than 6 channels)
  TunnelState state;
  MockFaults faults;
  Load6 f;
  {
    std::lock_guard lock(mutex_);
    state = state_;
    faults = cfg_.faults;
  }
  f = balance_load(state);
  const Load6 cell_v = cfg_.c_true.partialPivLu().solve(f);

  const std::size_t nch = acq_.channels.size();
  const std::size_t scans = acq_.scans;
  const RangeInfo range = cfg_.ranges[acq_.range];
  const double span = range.max - range.min;
  const double full = static_cast<double>(maxdata_);
  const double period = 1.0 / acq_.rate_hz;

  // Per channel in scan order: steady volts, drift, noise, hum phase.
  std::vector<double> steady(nch), drift(nch), sigma(nch), phase(nch);
  for (std::size_t k = 0; k < nch; ++k) {
    const unsigned ch = acq_.channels[k];
    const bool cell = ch < 6;
    steady[k] = cell ? cell_v[ch] + cfg_.zero_offset_v[ch] : 0.0;
    drift[k] = cell ? cfg_.drift_v_per_s[ch] : 0.0;
    sigma[k] = cell ? cfg_.noise_v[ch] : cfg_.spare_noise_v;
    phase[k] = hum_phase_[ch];
  }

  Point p;
  p.device = "mock";
  p.channels = acq_.channels;
  p.ranges.assign(nch, range);
  p.maxdata.assign(nch, maxdata_);
  p.rate_hz = acq_.rate_hz;
  p.hardware_timed = true;
  p.scans = scans;
  // On the mock's own clock, which its drift follows (a point's time is what a zero drift is
  // interpolated in): the simulated seconds from an epoch, moved on to the wall clock when the
  // wall has run ahead (an idle mock), so that no point is dated before it was asked for. The
  // simulated seconds themselves, and so the points, do not depend on the wall clock.
  const auto simulated = std::chrono::duration_cast<std::chrono::system_clock::duration>(
      std::chrono::duration<double>(time_s_));
  epoch_ = std::max(epoch_, std::chrono::system_clock::now() - simulated);
  p.started = epoch_ + simulated;
  p.converter = "linear";
  p.raw.resize(scans * nch);
  p.volts.resize(scans * nch);
  const auto wall0 = std::chrono::steady_clock::now();

  const double omega = 2.0 * std::numbers::pi * cfg_.hum_hz;
  const std::size_t report_every = progress_interval(acq_.rate_hz);
  for (std::size_t s = 0; s < scans; ++s) {
    if (faults.vanish_after_scans && scans_since_open_ + s >= *faults.vanish_after_scans) {
      open_ = false;
      unplugged_ = faults.stays_gone;
      time_s_ += static_cast<double>(s) * period;
      throw AcquisitionError(ErrorKind::DeviceGone, "mock",
                             "scan " + std::to_string(s + 1) + " of " + std::to_string(scans),
                             "the mock board vanished (injected fault)",
                             advice_for(ErrorKind::DeviceGone, "mock"));
    }
    if ((s & 63) == 0 && stop.stop_requested()) {
      time_s_ += static_cast<double>(s) * period;
      throw cancellation("mock", "scan " + std::to_string(s + 1) + " of " + std::to_string(scans));
    }
    const double ts = time_s_ + static_cast<double>(s) * period;
    for (std::size_t k = 0; k < nch; ++k) {
      const double t = ts + static_cast<double>(k) * cfg_.convert_interval_s;
      double v;
      if (faults.stuck_channel && *faults.stuck_channel == k) {
        v = faults.stuck_volts;
      } else if (faults.saturated_channel && *faults.saturated_channel == k) {
        v = range.max + 0.5 * span;
      } else {
        v = steady[k] + drift[k] * t + cfg_.hum_v * std::sin(omega * t + phase[k]);
        if (sigma[k] > 0.0) v += sigma[k] * gaussian();
      }
      // The converter: nearest count, held at the ends of its scale (which is what a real ADC
      // does; the ends are flagged as out of range by summarize(), never passed off as data).
      double code = std::nearbyint((v - range.min) / span * full);
      code = std::clamp(code, 0.0, full);
      const auto raw = static_cast<std::uint32_t>(code);
      p.raw[s * nch + k] = raw;
      p.volts[s * nch + k] = range.min + span * static_cast<double>(raw) / full;  // comedi_to_phys
    }
    if (cfg_.realtime) {
      const auto due =
          wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(static_cast<double>(s + 1) * period));
      while (std::chrono::steady_clock::now() < due && !stop.stop_requested())
        std::this_thread::sleep_until(
            std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
    }
    if (progress && ((s + 1) % report_every == 0 || s + 1 == scans))
      progress({s + 1, scans, std::span<const double>(p.volts.data() + s * nch, nch)});
  }
  time_s_ += static_cast<double>(scans) * period;
  scans_since_open_ += scans;
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  p.stats = summarize(p);
  return p;
}

}  // namespace tl::daq
