// The Comedi device against scripted boards: counts to volts — the ends of the scale, a
// soft-calibration file, a board's saved calibration written to its calibration DACs.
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
  EXPECT_EQ(p.converter, "softcal /var/lib/comedi/calibrations/das16_das-16_comedi0");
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

TEST(ComediFake, BoardWithCalibrationDacsHasItsSavedCalibrationAppliedForTheRangeAndReference) {
  // An NI E-series board's driver resets its calibration DACs on attach; comedi_calibrate's
  // file must be written back for the channels, range and reference in use, every point.
  fake::install(fake::ni_e_series());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(3);
  cfg.range = 2;
  cfg.aref = Aref::Differential;
  dev.configure(cfg);
  const Point p = dev.acquire();
  const std::string file = "/var/lib/comedi/calibrations/ni_pcimio_pci-6035e_comedi0";
  EXPECT_EQ(p.converter, "linear, calibration " + file + " applied");
  ASSERT_EQ(fake::calls().calibrations_applied.size(), 6u);
  for (unsigned k = 0; k < 6; ++k)
    EXPECT_EQ(fake::calls().calibrations_applied[k], CR_PACK(k, 2, AREF_DIFF));
  // The notebook keeps a point's notes: they say how its volts were made.
  ASSERT_FALSE(p.notes.empty());
  EXPECT_EQ(p.notes.back(), "volts: " + p.converter);
  // Set by the DACs, read on the nominal line (±0.5 V, 16 bits); exact up to one multiply-divide.
  EXPECT_NEAR(p.volts_at(2, 3), linear_volts(302, -0.5, 0.5, 65535), 1e-12);
}

TEST(ComediFake, BoardWithCalibrationDacsButNoSavedCalibrationSaysItIsUncalibrated) {
  Board b = fake::ni_e_series();
  b.calibration_file_exists = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(3));
  const Point p = dev.acquire();
  EXPECT_NE(p.converter.find("uncalibrated"), std::string::npos) << p.converter;
  EXPECT_NE(p.converter.find("comedi_calibrate -f /dev/comedi0"), std::string::npos);
  EXPECT_TRUE(fake::calls().calibrations_applied.empty());
  ASSERT_FALSE(p.notes.empty());
  EXPECT_EQ(p.notes.back(), "volts: " + p.converter);
}

TEST(ComediFake, SavedCalibrationWithoutTheRangeInUseIsNotPassedOffAsApplied) {
  Board b = fake::ni_e_series();
  b.calibration_covers = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(3));
  const Point p = dev.acquire();
  EXPECT_NE(p.converter.find("has no entry for every channel"), std::string::npos) << p.converter;
}

TEST(ComediFake, BoardWithoutCalibrationDacsIsLinearNotHardcal) {
  // comedilib's comedi_get_hardcal_converter succeeds with the nominal line on every board (the
  // fake's too), so "hardcal" would claim a calibration that never happened.
  fake::install(fake::das16());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(3));
  const Point p = dev.acquire();
  EXPECT_EQ(p.converter, "linear");
  EXPECT_TRUE(fake::calls().calibrations_applied.empty());
  EXPECT_NEAR(p.volts_at(2, 3), linear_volts(302, -10, 10, 4095), 1e-12);
}

}  // namespace
}  // namespace tl::daq
