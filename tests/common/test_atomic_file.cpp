// Output files: whole or not at all, and never a device or a link replaced by a plain file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "tests/support/command.hpp"

namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("tl_atomic_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

std::string slurp(const fs::path& p) { return tl::test::file_text(p); }

}  // namespace

TEST(AtomicFile, ReplacesAFileWholeAndLeavesNoTemporaryBehind) {
  Scratch s;
  const auto f = s.dir / "table.csv";
  tl::write_file_atomically(f, "first");
  tl::write_file_atomically(f, "second");
  EXPECT_EQ(slurp(f), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(s.dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, WritesThroughALinkAndKeepsTheLink) {
  Scratch s;
  fs::create_directories(s.dir / "real");
  const auto target = s.dir / "real" / "c.json";
  tl::write_file_atomically(target, "old");
  const auto link = s.dir / "latest.json";
  fs::create_symlink(target, link);
  tl::write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link))) << "the link was replaced by a file";
  EXPECT_EQ(slurp(target), "new");
}

TEST(AtomicFile, WritesIntoAFifoInsteadOfReplacingIt) {
  // A FIFO stands for every special file (/dev/null, a terminal): renaming a temporary over it
  // would replace the device with a plain file.
  Scratch s;
  const auto fifo = s.dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  tl::write_file_atomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST(AtomicFile, NamesThePathWhenItCannotWriteAndChangesNothing) {
  Scratch s;
  const auto missing = s.dir / "no" / "such" / "x.csv";
  try {
    tl::write_file_atomically(missing, "x");
    FAIL() << "writing into a missing folder succeeded";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(tl::write_file_atomically(s.dir, "x"), tl::InputError);  // a folder
  EXPECT_TRUE(fs::is_directory(s.dir));
  EXPECT_EQ(std::distance(fs::directory_iterator(s.dir), fs::directory_iterator()), 0);
}
