// libFuzzer target: a calibration JSON file (version 2 or the legacy 1) is refused with
// tl::InputError naming it, or loads with finite cases and a finite report.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "calibration/calibration_file.hpp"
#include "calibration/cases_csv.hpp"
#include "fit_check.hpp"

namespace {

void load_and_check(const std::filesystem::path& file, std::string_view bytes) {
  tl::fuzz::write_bytes(file, bytes);
  tl::fuzz::read_or_refuse(file, bytes, [&] {
    const tl::calibration::CalibrationFile f = tl::calibration::load_calibration(file);
    tl::calibration::fuzz::require_finite_cases(f.cases);
    tl::calibration::fuzz::require_finite_report(f.report);
    const tl::calibration::Balance balance = f.balance();
    tl::fuzz::require_finite(balance.C, "the balance's C in SI");
    tl::fuzz::require_finite(balance.residual_covariance, "the balance's covariance in SI");
  });
}

// A mutated payload almost never matches its checksum, so the fuzzer would only ever test the
// checksum check. The same document signed again with the sum of its version reaches every
// check behind it, for version 1 (FNV-1a) as for version 2 (SHA-256).
std::optional<std::string> signed_again(std::string_view bytes) {
  const nlohmann::json doc = nlohmann::json::parse(bytes, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object() || !doc.contains("payload")) return std::nullopt;
  const auto version = doc.find("version");
  const int v = version != doc.end() && version->is_number_integer() ? version->get<int>() : 2;
  nlohmann::json resigned = doc;
  try {
    resigned["checksum"] = tl::calibration::payload_checksum(doc["payload"], v);
    return resigned.dump(2);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // text that is not UTF-8 cannot be dumped; the first pass saw it
  }
}

}  // namespace

// The fixtures hold a version-1 file; a version-2 seed is made from the example cases.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const auto corpus = tl::fuzz::corpus_dir(*argc, *argv);
  if (!corpus || std::filesystem::exists(*corpus / "seed-v2.json")) return 0;
  const auto table = tl::calibration::read_cases_csv(std::filesystem::path(TL_SOURCE_DIR) /
                                                     "examples/calibration/table-5.2-cases.csv");
  tl::fuzz::write_bytes(*corpus / "seed-v2.json",
                        tl::calibration::to_json_text(tl::calibration::make_calibration_file(
                            table.cases, table.units, "table-5.2-cases.csv")));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  load_and_check(tl::fuzz::scratch_dir() / "calibration.json", bytes);
  if (const auto resigned = signed_again(bytes))
    load_and_check(tl::fuzz::scratch_dir() / "calibration-signed.json", *resigned);
  return 0;
}
