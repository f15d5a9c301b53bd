// libFuzzer target: `tunnellab db check` on any bytes refuses with tl::StorageError naming the
// file, or reports; either way the file is byte for byte what it was.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "db/database.hpp"
#include "db/store.hpp"
#include "tests/db/db_fixtures.hpp"
#include "tests/support/fuzz_invariants.hpp"

namespace fs = std::filesystem;

namespace {

// A notebook as a recorder leaves it (a vehicle, a calibration, a fit, a run with points),
// rewritten with 512-byte pages and no WAL so that it fits in a fuzz input, where mutations of
// its records reach the checksum checks and not only SQLite's header checks.
void write_seed_notebook(const fs::path& corpus) {
  const fs::path seed = corpus / "seed-notebook.sqlite";
  if (fs::exists(seed)) return;
  const fs::path made = tl::fuzz::scratch_dir() / "seed.sqlite";
  fs::remove(made);
  {
    tl::db::OpenOptions options;
    options.mode = tl::db::OpenMode::CreateOrOpen;
    options.durability = tl::db::Durability::Process;
    tl::db::Store store(made, options);
    const auto s = tl::db::testing::seed(store);
    for (int k = 1; k <= 2; ++k)
      store.add_point(tl::db::testing::make_point(s.run, k, 6, 4),
                      tl::db::testing::make_reduction(k, s.calibration, {s.fit}));
    store.finish_run(s.run, tl::db::RunStatus::Complete);
  }
  SQLite::Database db(made.string(), SQLite::OPEN_READWRITE);
  db.exec("PRAGMA journal_mode = DELETE");
  db.exec("PRAGMA page_size = 512");
  db.exec("VACUUM");
  fs::copy_file(made, seed);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  if (const auto corpus = tl::fuzz::corpus_dir(*argc, *argv)) write_seed_notebook(*corpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  const fs::path file = tl::fuzz::scratch_dir() / "notebook.sqlite";
  for (const char* sidecar : {"-wal", "-shm", "-journal"}) fs::remove(file.string() + sidecar);
  tl::fuzz::write_bytes(file, bytes);
  tl::fuzz::read_or_refuse<tl::StorageError>(file, bytes, [&] {
    tl::db::OpenOptions options;
    options.mode = tl::db::OpenMode::ReadOnly;  // as `db check` opens it
    options.busy_timeout_ms = 0;                // nobody else has this file
    const tl::db::Database database(file, options);
    const tl::db::CheckReport report = database.check();
    if (report.integrity.empty()) tl::fuzz::violated("the check reports no integrity verdict");
  });
  return 0;
}
