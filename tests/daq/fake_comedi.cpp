// A link-time fake of comedilib's device, data-read and calibration functions over scripted boards.
#include "tests/daq/fake_comedi.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

#include "tests/daq/fake_comedi_state.hpp"

namespace tl::daq::fake {

Calls g_calls;
std::uint64_t g_now_ns = 0;
std::map<int, comedi_t*> g_handles;

namespace {
std::vector<Board> g_boards;
int g_errno = 0;
int g_oor = COMEDI_OOR_NAN;
int g_next_fd = 1000;  // far above the test process's own descriptors
comedi_calibration_t g_calibration{};
}  // namespace

int fail(int e) {
  g_errno = e;
  errno = e;
  return -1;
}

void install(std::vector<Board> boards) {
  g_boards = std::move(boards);
  g_calls = Calls{};
  g_now_ns = 0;
  g_errno = 0;
  g_oor = COMEDI_OOR_NAN;  // comedilib's default: the code under test must change it
}

Board& board(const std::string& path) {
  for (auto& b : g_boards)
    if (b.path == path) return b;
  throw std::logic_error("no fake board at " + path);
}

Calls& calls() { return g_calls; }

Board* find(const std::string& path) {
  for (auto& b : g_boards)
    if (b.path == path) return &b;
  return nullptr;
}

Board& of(comedi_t* it) { return board(it->path); }

// Sample value of the next sample of channel ch (advances the channel's counter).
lsampl_t next_sample(comedi_t* it, unsigned ch) {
  if (it->per_channel.size() <= ch) it->per_channel.resize(ch + 1, 0);
  return of(it).sample(it->per_channel[ch]++, ch);
}

}  // namespace tl::daq::fake

using namespace tl::daq::fake;

extern "C" {

comedi_t* comedi_open(const char* fn) {
  ++g_calls.opens;
  Board* b = find(fn);
  if (!b) {
    fail(ENOENT);
    return nullptr;
  }
  if (b->open_errno != 0) {
    fail(b->open_errno);
    return nullptr;
  }
  auto* it = new comedi_t_struct;
  it->path = fn;
  it->fd = g_next_fd++;
  g_handles[it->fd] = it;
  return it;
}

int comedi_close(comedi_t* it) {
  ++g_calls.closes;
  g_handles.erase(it->fd);
  delete it;
  return 0;
}

int comedi_errno(void) { return g_errno; }

const char* comedi_strerror(int errnum) { return std::strerror(errnum); }

int comedi_fileno(comedi_t* it) { return it->fd; }

enum comedi_oor_behavior comedi_set_global_oor_behavior(enum comedi_oor_behavior behavior) {
  const auto old = static_cast<comedi_oor_behavior>(g_oor);
  g_oor = behavior;
  g_calls.oor_behavior = behavior;
  return old;
}

const char* comedi_get_driver_name(comedi_t* it) { return of(it).driver.c_str(); }
const char* comedi_get_board_name(comedi_t* it) { return of(it).board.c_str(); }

// The analog input (when there is one), a digital I/O, then the calibration DACs (when there are).
int comedi_get_n_subdevices(comedi_t* it) {
  const Board& b = of(it);
  return (b.has_ai ? 2 : 1) + (b.has_caldacs ? 1 : 0);
}

int comedi_get_subdevice_type(comedi_t* it, unsigned int subdevice) {
  const Board& b = of(it);
  if (b.has_ai && subdevice == b.ai_subdevice) return COMEDI_SUBD_AI;
  const unsigned n = static_cast<unsigned>(comedi_get_n_subdevices(it));
  if (b.has_caldacs && subdevice == n - 1) return COMEDI_SUBD_CALIB;
  if (subdevice < n) return COMEDI_SUBD_DIO;
  return fail(EINVAL);
}

int comedi_find_subdevice_by_type(comedi_t* it, int type, unsigned int start) {
  const int n = comedi_get_n_subdevices(it);
  for (int i = static_cast<int>(start); i < n; ++i)
    if (comedi_get_subdevice_type(it, static_cast<unsigned>(i)) == type) return i;
  return fail(ENODEV);
}

int comedi_get_subdevice_flags(comedi_t* it, unsigned int subdevice) {
  const Board& b = of(it);
  if (!(b.has_ai && subdevice == b.ai_subdevice)) return SDF_READABLE | SDF_WRITABLE;
  int f = SDF_READABLE | b.arefs;
  if (b.commands) f |= SDF_CMD | SDF_CMD_READ;
  if (b.lsampl) f |= SDF_LSAMPL;
  if (b.soft_calibrated) f |= SDF_SOFT_CALIBRATED;
  return f;
}

int comedi_get_n_channels(comedi_t* it, unsigned int subdevice) {
  const Board& b = of(it);
  return (b.has_ai && subdevice == b.ai_subdevice) ? static_cast<int>(b.n_channels) : 8;
}

lsampl_t comedi_get_maxdata(comedi_t* it, unsigned int subdevice, unsigned int) {
  const Board& b = of(it);
  return (b.has_ai && subdevice == b.ai_subdevice) ? b.maxdata : 1;
}

int comedi_get_n_ranges(comedi_t* it, unsigned int subdevice, unsigned int) {
  const Board& b = of(it);
  return (b.has_ai && subdevice == b.ai_subdevice) ? static_cast<int>(b.ranges.size()) : 1;
}

comedi_range* comedi_get_range(comedi_t* it, unsigned int, unsigned int, unsigned int range) {
  Board& b = of(it);
  if (range >= b.ranges.size()) {
    fail(EINVAL);
    return nullptr;
  }
  return &b.ranges[range];
}

int comedi_get_read_subdevice(comedi_t* it) {
  const Board& b = of(it);
  return b.commands ? static_cast<int>(b.ai_subdevice) : -1;
}

int comedi_set_read_subdevice(comedi_t*, unsigned int) { return fail(EINVAL); }

double comedi_to_phys(lsampl_t data, comedi_range* rng, lsampl_t maxdata) {
  // As comedilib: NaN at the ends of the scale unless the behaviour was set to COMEDI_OOR_NUMBER.
  if (!rng || maxdata == 0) return std::nan("");
  if (g_oor == COMEDI_OOR_NAN && (data == 0 || data == maxdata)) return std::nan("");
  return rng->min +
         (rng->max - rng->min) * static_cast<double>(data) / static_cast<double>(maxdata);
}

double comedi_to_physical(lsampl_t data, const comedi_polynomial_t* p) {
  double value = 0.0, term = 1.0;
  for (unsigned i = 0; i <= p->order; ++i) {
    value += p->coefficients[i] * term;
    term *= static_cast<double>(data) - p->expansion_origin;
  }
  return value;
}

// comedi_data_read_delayed: the kernel refuses instructions on a subdevice that runs a command.
int comedi_data_read_delayed(comedi_t* it, unsigned int, unsigned int chan, unsigned int range,
                             unsigned int aref, lsampl_t* data, unsigned int nano_sec) {
  Board& b = of(it);
  ++g_calls.data_reads;
  g_calls.data_read_chanspecs.push_back(CR_PACK(chan, range, aref));
  g_calls.data_read_settle_ns.push_back(nano_sec);
  if (it->running) return fail(EBUSY);
  // The (k+1)-th sample of a channel opens scan k+1: the board is gone by then.
  if (it->per_channel.size() <= chan) it->per_channel.resize(chan + 1, 0);
  if (b.vanish_after_scans && it->per_channel[chan] >= *b.vanish_after_scans) return fail(ENODEV);
  *data = next_sample(it, chan);
  return 1;
}

comedi_calibration_t* comedi_parse_calibration_file(const char*) {
  for (const auto& b : g_boards)
    if ((b.soft_calibrated || b.has_caldacs) && b.calibration_file_exists) return &g_calibration;
  return fail(ENOENT), nullptr;
}

// As comedilib: <driver>_<board>_comedi<minor> under /var/lib/comedi/calibrations.
char* comedi_get_default_calibration_path(comedi_t* it) {
  const Board& b = of(it);
  const std::string minor = b.path.substr(b.path.find_last_not_of("0123456789") + 1);
  return strdup(
      ("/var/lib/comedi/calibrations/" + b.driver + "_" + b.board + "_comedi" + minor).c_str());
}

// Writes the board's calibration DACs for one channel, range and reference (comedilib's
// apply_calibration over the parsed file): -1 when the file has no entry for them.
int comedi_apply_parsed_calibration(comedi_t* it, unsigned int, unsigned int channel,
                                    unsigned int range, unsigned int aref,
                                    const comedi_calibration_t* calibration) {
  const Board& b = of(it);
  if (!b.has_caldacs || !calibration || !b.calibration_covers) return fail(EINVAL);
  g_calls.calibrations_applied.push_back(CR_PACK(channel, range, aref));
  return 0;
}

void comedi_cleanup_calibration(comedi_calibration_t*) {}

int comedi_get_softcal_converter(unsigned, unsigned, unsigned, enum comedi_conversion_direction,
                                 const comedi_calibration_t* calibration, comedi_polynomial_t* p) {
  for (const auto& b : g_boards)
    if (b.soft_calibrated && b.softcal && calibration) {
      *p = *b.softcal;
      return 0;
    }
  return fail(EINVAL);
}

// As comedilib: always the range's nominal line, whatever the board (lib/calib.c). The device
// does not call it for that reason; it is here so that nothing can rely on a kinder one.
int comedi_get_hardcal_converter(comedi_t* it, unsigned subdevice, unsigned channel, unsigned range,
                                 enum comedi_conversion_direction, comedi_polynomial_t* p) {
  const comedi_range* r = comedi_get_range(it, subdevice, channel, range);
  if (!r) return -1;
  p->order = 1;
  p->expansion_origin = 0.0;
  p->coefficients[0] = r->min;
  p->coefficients[1] = (r->max - r->min) / comedi_get_maxdata(it, subdevice, channel);
  return 0;
}

}  // extern "C"
