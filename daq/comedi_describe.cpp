// A Comedi device file's board and subdevices, as `tunnellab devices` lists them.
#include "daq/comedi_describe.hpp"

#include <comedilib.h>

#include "daq/comedi_terms.hpp"

namespace tl::daq {

namespace {

std::string subdevice_type_name(int type) {
  switch (type) {
    case COMEDI_SUBD_UNUSED:
      return "unused";
    case COMEDI_SUBD_AI:
      return "analog input";
    case COMEDI_SUBD_AO:
      return "analog output";
    case COMEDI_SUBD_DI:
      return "digital input";
    case COMEDI_SUBD_DO:
      return "digital output";
    case COMEDI_SUBD_DIO:
      return "digital I/O";
    case COMEDI_SUBD_COUNTER:
      return "counter";
    case COMEDI_SUBD_TIMER:
      return "timer";
    case COMEDI_SUBD_MEMORY:
      return "memory";
    case COMEDI_SUBD_CALIB:
      return "calibration";
    case COMEDI_SUBD_PROC:
      return "processor";
    case COMEDI_SUBD_SERIAL:
      return "serial";
    case COMEDI_SUBD_PWM:
      return "pwm";
    default:
      return "type " + std::to_string(type);
  }
}

SubdeviceSummary describe_subdevice(comedi_t* dev, unsigned index) {
  SubdeviceSummary s;
  s.index = index;
  s.type = subdevice_type_name(comedi_get_subdevice_type(dev, index));
  const int nch = comedi_get_n_channels(dev, index);
  s.channels = nch > 0 ? static_cast<unsigned>(nch) : 0;
  const int flags = comedi_get_subdevice_flags(dev, index);
  s.commands = flags >= 0 && (flags & SDF_CMD);
  if (nch > 0) {
    s.maxdata = comedi_get_maxdata(dev, index, 0);
    const int nr = comedi_get_n_ranges(dev, index, 0);
    for (int r = 0; r < nr; ++r)
      if (const comedi_range* rg = comedi_get_range(dev, index, 0, static_cast<unsigned>(r)))
        s.ranges.push_back(detail::to_range_info(*rg));
  }
  return s;
}

}  // namespace

BoardSummary describe_comedi_board(const std::string& path) {
  BoardSummary b;
  b.path = path;
  comedi_t* dev = comedi_open(path.c_str());
  if (!dev) {
    b.error = detail::open_error(path).what();
    return b;
  }
  const char* drv = comedi_get_driver_name(dev);
  const char* brd = comedi_get_board_name(dev);
  b.driver = drv ? drv : "";
  b.board = brd ? brd : "";
  const int n = comedi_get_n_subdevices(dev);
  for (int i = 0; i < n; ++i)
    b.subdevices.push_back(describe_subdevice(dev, static_cast<unsigned>(i)));
  if (n < 0) b.error = std::string("comedi_get_n_subdevices: ") + comedi_strerror(comedi_errno());
  comedi_close(dev);
  return b;
}

}  // namespace tl::daq
