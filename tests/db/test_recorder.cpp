// A run's recorder: named when the run begins, told alive or gone later, and a run whose
// recorder died closed by the next one.
#include "db/recorder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "db/store.hpp"
#include "tests/db/db_fixtures.hpp"

namespace tl::db {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The recorder text of a child process that has already ended (a recorder killed with -9 is
// no different once it is gone).
std::string recorder_of_an_ended_process() {
  int channel[2];
  if (::pipe(channel) != 0) return {};
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string me = this_recorder();
    const ssize_t written = ::write(channel[1], me.data(), me.size());
    ::_exit(written == static_cast<ssize_t>(me.size()) ? 0 : 1);
  }
  ::close(channel[1]);
  char text[256] = {};
  const ssize_t n = ::read(channel[0], text, sizeof text - 1);
  ::close(channel[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
}

TEST(Recorder, ThisProcessIsAliveAndAnEndedOneIsGone) {
  const std::string me = this_recorder();
  ASSERT_THAT(me, StartsWith("host="));
  EXPECT_THAT(me, HasSubstr(" pid=" + std::to_string(::getpid()) + " start="));
  EXPECT_EQ(recorder_state(me), RecorderState::Alive);
  const std::string ended = recorder_of_an_ended_process();
  ASSERT_FALSE(ended.empty());
  EXPECT_NE(ended, me);
  EXPECT_EQ(recorder_state(ended), RecorderState::Gone);
}

TEST(Recorder, APidReusedByAnotherProcessIsNotTakenForTheRecorder) {
  // Same host and pid (this process) but another start time: the recorder that had this pid
  // ended and the number was given to someone else.
  std::string me = this_recorder();
  const auto start = me.find(" start=");
  ASSERT_NE(start, std::string::npos);
  const std::string other_start = me.substr(0, start) + " start=1";
  EXPECT_EQ(recorder_state(other_start), RecorderState::Gone);
}

TEST(Recorder, AnotherMachinesOrAnUnnamedRecorderIsNotJudged) {
  EXPECT_EQ(recorder_state(""), RecorderState::ElsewhereOrUnknown);
  EXPECT_EQ(recorder_state("host=tunnel-pc-2 pid=1 start=5"), RecorderState::ElsewhereOrUnknown);
  EXPECT_EQ(recorder_host("host=tunnel-pc-2 pid=1 start=5"), "tunnel-pc-2");
  EXPECT_EQ(recorder_state("host=x pid=notanumber start=5"), RecorderState::ElsewhereOrUnknown);
}

TEST(Recorder, TheNextRunClosesARunWhoseRecorderIsGoneAndLeavesLiveOnesOpen) {
  testing::TempDir dir;
  Store store(dir / "lab.tldb", OpenOptions{OpenMode::CreateOrOpen});
  const testing::Seeded ids = testing::seed(store);  // an open run of this (live) process
  EXPECT_EQ(store.run(ids.run)->recorder, this_recorder());
  RunRecord killed;
  killed.vehicle_id = ids.vehicle;
  killed.recorder = recorder_of_an_ended_process();
  const Id dead = store.begin_run(killed);
  store.add_point(testing::make_point(dead, 1));
  ASSERT_EQ(store.run(dead)->status, RunStatus::Open);

  // The next run (another machine's, here) closes it as it begins.
  RunRecord elsewhere = killed;
  elsewhere.recorder = "host=another-machine pid=1 start=1";
  const Id remote = store.begin_run(elsewhere);
  RunRecord next;
  next.vehicle_id = ids.vehicle;
  store.begin_run(next);
  const RunRecord closed = *store.run(dead);
  EXPECT_EQ(closed.status, RunStatus::Aborted);
  EXPECT_FALSE(closed.finished_utc.empty());
  EXPECT_THAT(closed.notes, HasSubstr("ended without closing the run"));
  EXPECT_EQ(store.points(dead).size(), 1u);  // its points stay
  EXPECT_EQ(store.run(ids.run)->status, RunStatus::Open);  // alive: still recording
  EXPECT_EQ(store.run(remote)->status, RunStatus::Open);   // cannot be judged from here
}

}  // namespace
}  // namespace tl::db
