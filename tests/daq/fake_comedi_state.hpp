// What the fake comedilib's files share: the scripted boards, the open handles and the fake clock.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "tests/daq/fake_comedi.hpp"

// An open device file of the fake: its board, and the command it is running.
struct comedi_t_struct {
  std::string path;
  int fd = -1;
  bool running = false;                  // a command has been started and not cancelled
  std::optional<std::uint64_t> started;  // when its first scan began (a TRIG_INT start waits)
  std::uint64_t scan_ns = 0;             // its scan period
  std::size_t delivered_bytes = 0;       // bytes of it read so far
  std::vector<std::size_t> per_channel;  // samples taken so far of each channel
  unsigned char sample_bytes[sizeof(lsampl_t)] = {};  // the sample a read is in the middle of
};

namespace tl::daq::fake {

extern Calls g_calls;
extern std::uint64_t g_now_ns;              // the fake's clock; only poll's waits move it
extern std::map<int, comedi_t*> g_handles;  // the open handles by their file descriptor

int fail(int e);  // sets comedi_errno and errno, returns -1
Board& of(comedi_t* it);
lsampl_t next_sample(comedi_t* it, unsigned ch);  // advances the channel's counter

}  // namespace tl::daq::fake
