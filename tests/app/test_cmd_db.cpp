// tunnellab db init|check|runs|points, run as a person would: output, exit status, files.
#include <SQLiteCpp/Database.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "db/store.hpp"
#include "tests/db/db_fixtures.hpp"
#include "tests/support/command.hpp"

namespace tl::db {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

tl::test::CommandResult tunnellab(const std::string& args) {
  return tl::test::run_tunnellab(args, tl::test::Streams::Merged);
}

TEST(CmdDb, InitCreatesThenLeavesAlone) {
  TempDir dir;
  const auto file = (dir / "lab.tldb").string();
  auto out = tunnellab("db init --db " + file);
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("created"));
  out = tunnellab("db init --db " + file);
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("nothing to do"));
}

TEST(CmdDb, CheckPassesAGoodFileAndFailsATamperedOne) {
  TempDir dir;
  const auto file = dir / "lab.tldb";
  {
    OpenOptions o;
    o.mode = OpenMode::CreateOrOpen;
    Store store(file, o);
    testing::seed(store);
  }
  auto out = tunnellab("db check --db " + file.string());
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("integrity        ok"));
  {
    SQLite::Database raw(file.string(), SQLite::OPEN_READWRITE);
    raw.exec("UPDATE calibration_matrix SET value = value + 1 WHERE row = 0 AND col = 0");
  }
  out = tunnellab("db check --db " + file.string());
  EXPECT_EQ(out.status, 1) << out.out;
  EXPECT_THAT(out.out, HasSubstr("matrix or cases do not match the checksum"));
}

TEST(CmdDb, RunsAndPointsPrintReadableTables) {
  TempDir dir;
  const auto file = dir / "lab.tldb";
  {
    OpenOptions o;
    o.mode = OpenMode::CreateOrOpen;
    Store store(file, o);
    const auto ids = testing::seed(store);
    for (int seq = 1; seq <= 3; ++seq)
      store.add_point(testing::make_point(ids.run, seq),
                      testing::make_reduction(seq, ids.calibration));
  }
  auto out = tunnellab("db runs --db " + file.string());
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("csdl"));
  EXPECT_THAT(out.out, HasSubstr("balance-2026-12"));
  EXPECT_THAT(out.out, HasSubstr("A. Student"));
  out = tunnellab("db points --db " + file.string() + " --run 1");
  EXPECT_EQ(out.status, 0) << out.out;
  // Point 3: U = 0.3 + 1/3 m/s, Cs = -0.1 * 3 / 3 = -0.1, as make_point/make_reduction define;
  // shown in ft/s without a rig file (0.6333 / 0.3048 = 2.0779), in m/s when asked.
  EXPECT_THAT(out.out, HasSubstr("U [ft/s]"));
  EXPECT_THAT(out.out, HasSubstr("2.0779"));
  EXPECT_THAT(out.out, HasSubstr("-0.10000"));
  out = tunnellab("db points --db " + file.string() + " --run 1 --speed-unit m/s --length-unit m");
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("U [m/s]"));
  EXPECT_THAT(out.out, HasSubstr("height [m]"));
  EXPECT_THAT(out.out, HasSubstr("0.6333"));
  out = tunnellab("db points --db " + file.string() + " --run 7");
  EXPECT_EQ(out.status, 2) << out.out;
  EXPECT_THAT(out.out, HasSubstr("there is no run 7"));
}

TEST(CmdDb, ASessionRunCountsItsReadingsAndIsNotShownAsUnreduced) {
  TempDir dir;
  const auto file = dir / "lab.tldb";
  {
    Store store(file, OpenOptions{OpenMode::CreateOrOpen});
    RunRecord session;
    session.kind = RunKind::Calibration;
    session.device = "mock";
    const Id run = store.begin_run(session);
    for (int s = 1; s <= 3; ++s) {
      PointRecord p = testing::make_point(run, s, 6, 10);
      p.kind = s == 1 ? PointKind::Zero : PointKind::CalibrationCase;
      store.add_point(p);
    }
  }
  auto out = tunnellab("db runs --db " + file.string());
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_THAT(out.out, HasSubstr("(calibration)"));
  EXPECT_THAT(out.out, HasSubstr("2 cases"));
  // Its cases have no reductions, and that is not a run with unreduced points.
  EXPECT_THAT(out.out, ::testing::Not(HasSubstr("reduced/measured")));
  out = tunnellab("db points --db " + file.string() + " --run 1");
  EXPECT_THAT(out.out, HasSubstr("1 zero reading, 2 calibration cases"));
  EXPECT_THAT(out.out, ::testing::Not(HasSubstr("0 points")));
}

TEST(CmdDb, ANonDatabaseFileIsRefusedWithExitStatusOneAndKept) {
  TempDir dir;
  const auto file = dir / "notes.txt";
  testing::write_file(file, "not a database\n");
  for (const char* verb : {"init", "check", "runs"}) {
    const auto out = tunnellab(std::string("db ") + verb + " --db " + file.string());
    EXPECT_EQ(out.status, 1) << verb << ": " << out.out;
    EXPECT_THAT(out.out, HasSubstr("not a TunnelLab database"));
  }
  EXPECT_EQ(testing::file_bytes(file), "not a database\n");
}

}  // namespace
}  // namespace tl::db
