// Three real boards as the fake comedilib plays them, from their kernel drivers' limits.
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq::fake {

// das16.c, board "das-16" (MetraByte/Keithley DAS-16, the family of the thesis's Dash-16), with
// its DMA channel configured (comedi_config ... das16 0x300,0,3): without one the driver offers
// no commands. A non-burst DAS-16 offers only scans that follow each other on the conversion
// timer (scan_begin TRIG_FOLLOW, convert TRIG_TIMER or TRIG_EXT), at ai_speed 15000 ns, from an
// 8254 on a 1 MHz clock; its channel list must be consecutive channels at one gain; the DMA
// buffer is moved by a 50 ms timer (timer_period() = HZ / 20) whatever the command's flags. 12
// bits, 16 single-ended inputs (SDF_GROUND), the range set by switches: no calibration DACs.
Board das16() {
  Board b;
  b.driver = "das16";
  b.board = "das-16";
  b.n_channels = 16;
  b.maxdata = 4095;
  b.ranges = {{-10.0, 10.0, UNIT_volt}};
  b.arefs = SDF_GROUND;
  b.start_srcs = TRIG_NOW;
  b.scan_begin_srcs = TRIG_FOLLOW;
  b.convert_srcs = TRIG_TIMER | TRIG_EXT;
  b.ai_speed_ns = 15000;
  b.timer_ns = 1000;
  b.consecutive_channels = true;
  b.tick_ns = 50'000'000;
  return b;
}

// ni_pcimio.c, board "pci-6035e" (NI E series): 16 bits, 16 channels (any list), ai_speed
// 5000 ns, 20 MHz timebase (50 ns), a 512-sample FIFO handed over when half full unless the
// command asks for TRIG_WAKE_EOS, its dregs at the end; calibration DACs that the driver resets
// on attach, to be set from comedi_calibrate's saved file.
Board ni_e_series() {
  Board b;
  b.driver = "ni_pcimio";
  b.board = "pci-6035e";
  b.n_channels = 16;
  b.maxdata = 65535;
  b.ranges = {{-10.0, 10.0, UNIT_volt},
              {-5.0, 5.0, UNIT_volt},
              {-0.5, 0.5, UNIT_volt},
              {-0.05, 0.05, UNIT_volt}};
  b.arefs = SDF_GROUND | SDF_COMMON | SDF_DIFF | SDF_OTHER;
  b.start_srcs = TRIG_NOW | TRIG_INT | TRIG_EXT;
  b.scan_begin_srcs = TRIG_TIMER | TRIG_EXT;
  b.convert_srcs = TRIG_TIMER | TRIG_EXT;
  b.ai_speed_ns = 5000;
  b.timer_ns = 50;
  b.fifo_half_samples = 256;
  b.has_caldacs = true;
  return b;
}

// cb_pcidas.c, board "pci-das1602/16": 16 bits, ai_speed 5000 ns, a 10 MHz pacer (100 ns);
// FOLLOW or timed scans; consecutive channels at one range; a 512-sample FIFO whose
// half-full interrupt is the only delivery without TRIG_WAKE_EOS (its end-of-acquisition
// interrupt is reported as a bug and hands nothing over, so a short point never arrives);
// calibration DACs set by comedi_calibrate.
Board cb_pcidas() {
  Board b;
  b.driver = "cb_pcidas";
  b.board = "pci-das1602/16";
  b.n_channels = 16;
  b.maxdata = 65535;
  b.ranges = {{-10.0, 10.0, UNIT_volt}, {-5.0, 5.0, UNIT_volt}, {-2.5, 2.5, UNIT_volt},
              {-1.25, 1.25, UNIT_volt}, {0.0, 10.0, UNIT_volt}, {0.0, 5.0, UNIT_volt},
              {0.0, 2.5, UNIT_volt},    {0.0, 1.25, UNIT_volt}};
  b.arefs = SDF_GROUND | SDF_DIFF;
  b.start_srcs = TRIG_NOW | TRIG_EXT;
  b.scan_begin_srcs = TRIG_FOLLOW | TRIG_TIMER | TRIG_EXT;
  b.convert_srcs = TRIG_TIMER | TRIG_NOW | TRIG_EXT;
  b.ai_speed_ns = 5000;
  b.timer_ns = 100;
  b.consecutive_channels = true;
  b.fifo_half_samples = 256;
  b.flushes_at_end = false;
  b.has_caldacs = true;
  return b;
}

}  // namespace tl::daq::fake
