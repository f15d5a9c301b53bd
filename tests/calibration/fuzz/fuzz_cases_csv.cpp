// libFuzzer target: a cases CSV is refused with tl::InputError naming it, or calibrates finitely.
#include <cstddef>
#include <cstdint>

#include "calibration/cases_csv.hpp"
#include "fit_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  const auto file = tl::fuzz::scratch_dir() / "cases.csv";
  tl::fuzz::write_bytes(file, bytes);
  tl::fuzz::read_or_refuse(file, bytes, [&] {
    const tl::calibration::CasesTable table = tl::calibration::read_cases_csv(file);
    tl::fuzz::require_finite(table.units.load_to_si(), "the units' SI factors");
    tl::calibration::fuzz::fit_and_check(table.cases, file.string());
  });
  return 0;
}
