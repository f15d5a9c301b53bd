// libFuzzer target: a calibration schedule is refused with tl::InputError naming it, or gives
// finite loads (and, with readings, a finite calibration).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "calibration/schedule.hpp"
#include "fit_check.hpp"

namespace {

void check(const tl::calibration::Schedule& schedule, const std::string& source) {
  using tl::fuzz::require_finite;
  require_finite(schedule.units.load_to_si(), "the units' SI factors");
  for (const auto& s : schedule.sequences) {
    const std::string where = "sequence '" + s.name + "': ";
    require_finite(s.direction, where + "the direction");
    // The reader normalises the direction; 1e-12 is far above the rounding of one division.
    if (std::abs(s.direction.norm() - 1.0) > 1e-12) tl::fuzz::violated(where + "not a unit pull");
    require_finite(s.arm, where + "the arm");
    for (double w : s.weights) {
      require_finite(w, where + "a weight");
      if (!(w > 0.0)) tl::fuzz::violated(where + "a weight is not positive");
    }
    for (const auto& r : s.readings) require_finite(r, where + "a reading");
  }
  // Before any weight is hung the session plans the cases: every applied load must be a number.
  tl::calibration::fuzz::require_finite_cases(tl::calibration::planned_cases(schedule));
  if (schedule.has_readings())
    tl::calibration::fuzz::fit_and_check(tl::calibration::recorded_cases(schedule), source);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  const auto file = tl::fuzz::scratch_dir() / "schedule.toml";
  tl::fuzz::write_bytes(file, bytes);
  tl::fuzz::read_or_refuse(file, bytes,
                           [&] { check(tl::calibration::load_schedule(file), file.string()); });
  return 0;
}
