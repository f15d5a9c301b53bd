// The store tests' shared fixtures: scratch folders, files, points and a referenced run.
#include "tests/db/db_fixtures.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "db/hashes.hpp"
#include "tests/support/command.hpp"

namespace tl::db::testing {
namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string templ = (fs::temp_directory_path() / "tl-db-test-XXXXXX").string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
  path_ = templ;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string file_bytes(const fs::path& file) { return tl::test::file_text(file); }

std::string file_sha256(const fs::path& file) { return sha256_hex(file_bytes(file)); }

void write_file(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

namespace {
// splitmix64: a well-mixed, reproducible stream of numbers from a seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
}  // namespace

PointRecord make_point(Id run_id, int sequence, int channels, int scans) {
  PointRecord p;
  p.run_id = run_id;
  p.sequence = sequence;
  p.kind = sequence == 1 ? PointKind::Zero : PointKind::Measurement;
  p.speed_mps = 0.1 * sequence + 1.0 / 3.0;  // not a short decimal: REAL must keep every bit
  p.rpm = 100.0 + sequence;
  p.manometer_h_m = 0.25 + 1e-3 * sequence;
  p.manometer_h0_m = 0.01;
  p.height_m = 0.12 + 1e-4 * sequence;
  p.pitch_rad = -0.05 + 1e-3 * sequence;
  p.gap_over_d = 0.5 + 0.01 * sequence;
  p.acquired_utc = "2026-12-13T12:00:00.000Z";
  p.raw.channels = channels;
  p.raw.scans = scans;
  p.raw.counts.resize(static_cast<std::size_t>(channels) * static_cast<std::size_t>(scans));
  const std::uint64_t base =
      (static_cast<std::uint64_t>(run_id) << 40) ^ (static_cast<std::uint64_t>(sequence) << 20);
  for (std::size_t i = 0; i < p.raw.counts.size(); ++i)
    p.raw.counts[i] = static_cast<std::int32_t>(mix(base + i));  // full int32 range, signs too
  for (int c = 0; c < channels; ++c) {
    p.raw.volts_per_count.push_back(20.0 / 65535.0 * (1 + 0.001 * c));
    p.raw.volts_offset.push_back(-10.0 + 0.01 * c);
    p.mean_v.push_back(0.1 * c + 0.001 * sequence);
    p.std_v.push_back(0.002 + 1e-5 * c);
  }
  return p;
}

ReductionRecord make_reduction(int sequence, std::optional<Id> calibration_id,
                               std::vector<Id> fit_ids) {
  ReductionRecord r;
  r.calibration_id = calibration_id;
  r.fit_ids = std::move(fit_ids);
  for (int i = 0; i < 6; ++i) {
    r.loads(i) = (i + 1) * 1.5 + sequence / 7.0;
    r.u_loads(i) = 0.01 * (i + 1);
  }
  r.speed_mps = 0.1 * sequence + 1.0 / 3.0;
  r.density_kgm3 = 998.2;
  r.cs = -0.1 * sequence / 3.0;
  r.u_cs = 0.004;
  r.cx = 0.02;
  r.u_cx = 0.001;
  r.cy = 1e-3;
  r.u_cy = 2e-4;
  r.cz = r.cs;
  r.u_cz = 0.004;
  r.cm = 0.003 * sequence;
  r.u_cm = 0.0005;
  return r;
}

CalibrationRecord make_calibration(const std::string& name, double scale) {
  CalibrationRecord c;
  c.name = name;
  c.source_file = "calibration/" + name + ".toml";
  for (int r = 0; r < 6; ++r)
    for (int col = 0; col < 6; ++col)
      c.matrix(r, col) = scale * ((r == col ? 10.0 : 0.1) + r / 3.0 - col / 7.0);
  c.units = "N/V (Fx Fy Fz), N*m/V (Mx My Mz)";
  c.report_json = R"({"rms_residual": [0.01, 0.02]})";
  c.cases_json = R"([{"case": 1, "load": [10, 0, 0, 0, 0, 0]}])";
  c.calibrated_utc = "2026-12-01T09:00:00.000Z";
  return c;
}

VehicleRecord make_vehicle(const std::string& name) {
  VehicleRecord v;
  v.name = name;
  v.source_file = "examples/" + name + ".toml";
  v.geometry_text = "# " + name + "\nstations = [0.0, 0.1, 0.2]\nradii = [0.0, 0.03, 0.0]\n";
  v.frontal_area_m2 = 0.00282743338823081;
  v.length_m = 0.2;
  return v;
}

Seeded seed(Store& store) {
  Seeded s;
  s.vehicle = store.add_vehicle(make_vehicle("csdl"));
  s.calibration = store.add_calibration(make_calibration("balance-2026-12", 1.0));
  CorrectionFitRecord fit;
  fit.kind = FitKind::WindowDeflection;
  fit.model = "Fz = c0 + c1 U + c2 U^2";
  fit.coefficients = {0.01, -0.002, 0.0003};
  fit.data_json = R"([[1.0, 0.0087], [2.0, 0.0072]])";
  fit.residual = 1e-4;
  s.fit = store.add_fit(fit);
  RunRecord run;
  run.vehicle_id = s.vehicle;
  run.calibration_id = s.calibration;
  run.fit_ids = {s.fit};
  run.operator_name = "A. Student";
  run.device = "mock";
  run.configuration_json = R"({"points": 10})";
  s.run = store.begin_run(run);
  return s;
}

}  // namespace tl::db::testing
