// The Comedi device against scripted boards: counts to volts — the ends of the scale, a
// soft-calibration file, a hardware calibration.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "daq/comedi_device.hpp"
#include "tests/daq/comedi_fake_support.hpp"
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq {
namespace {

using fake::Board;

TEST(ComediFake, EndsOfTheScaleAreFlaggedAndStayNumbers) {
  Board b;
  // Channel 0 pinned at 0, channel 1 at maxdata (saturated both ways), the rest mid-scale.
  b.sample = [](std::size_t, unsigned ch) {
    return ch == 0 ? lsampl_t{0} : ch == 1 ? lsampl_t{4095} : lsampl_t{2048};
  };
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(40));
  const Point p = dev.acquire();
  EXPECT_EQ(fake::calls().oor_behavior, COMEDI_OOR_NUMBER);
  EXPECT_EQ(p.stats[0].out_of_range, 40u);
  EXPECT_EQ(p.stats[1].out_of_range, 40u);
  EXPECT_EQ(p.stats[2].out_of_range, 0u);
  EXPECT_EQ(p.out_of_range(), 80u);
  // Not clipped to anything else, not NaN: the ends of the ±10 V scale.
  EXPECT_DOUBLE_EQ(p.stats[0].mean_v, -10.0);
  EXPECT_DOUBLE_EQ(p.stats[1].mean_v, 10.0);
}

comedi_polynomial_t quadratic(double c0, double c1, double c2, double origin) {
  comedi_polynomial_t poly{};
  poly.coefficients[0] = c0;
  poly.coefficients[1] = c1;
  poly.coefficients[2] = c2;
  poly.expansion_origin = origin;
  poly.order = 2;
  return poly;
}

TEST(ComediFake, SoftCalibratedBoardConvertsThroughItsCalibrationPolynomial) {
  Board b;
  b.soft_calibrated = true;
  b.maxdata = 65535;
  b.softcal = quadratic(0.01, 3.0e-4, 1.0e-10, 32768.0);
  b.sample = [](std::size_t n, unsigned) { return static_cast<lsampl_t>(30000 + n); };
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(10));
  const Point p = dev.acquire();
  EXPECT_EQ(p.converter, "softcal /var/lib/comedi/calibrations/fake_das16_comedi0");
  for (std::size_t s = 0; s < 10; ++s) {
    const double x = 30000.0 + static_cast<double>(s) - 32768.0;
    EXPECT_NEAR(p.volts_at(s, 4), 0.01 + 3.0e-4 * x + 1.0e-10 * x * x, 1e-12);
  }
}

TEST(ComediFake, SoftCalibratedBoardWithoutCalibrationFileSaysItsVoltsAreUncalibrated) {
  Board b;
  b.soft_calibrated = true;
  b.calibration_file_exists = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(4));
  const Point p = dev.acquire();
  EXPECT_NE(p.converter.find("uncalibrated"), std::string::npos);
  EXPECT_NE(p.converter.find("comedi_soft_calibrate"), std::string::npos);
  EXPECT_NEAR(p.volts_at(1, 0), linear_volts(1, -10, 10, 4095), 1e-12);
}

TEST(ComediFake, NamedCalibrationFileThatCannotBeReadIsAnInputErrorNamingIt) {
  Board b;
  b.soft_calibrated = true;
  b.calibration_file_exists = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "/home/lab/das16.cal", 2.0});
  try {
    dev.open();
    FAIL() << "expected an InputError";
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.file(), "/home/lab/das16.cal");
  }
  EXPECT_FALSE(dev.is_open());
}

TEST(ComediFake, HardCalibratedBoardUsesItsHardcalConverter) {
  Board b;
  b.hardcal = quadratic(-10.0, 20.0 / 4095.0 * 1.001, 0.0, 0.0);  // a gain 0.1 % off nominal
  b.hardcal->order = 1;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(3));
  const Point p = dev.acquire();
  EXPECT_EQ(p.converter, "hardcal");
  EXPECT_NEAR(p.volts_at(2, 3), -10.0 + 20.0 / 4095.0 * 1.001 * 302.0, 1e-12);
}

}  // namespace
}  // namespace tl::daq
