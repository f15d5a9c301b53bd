// The Comedi device against scripted boards (a link-time fake of comedilib): opening a device
// file, what it tells of the board, the configurations it refuses, and `tunnellab devices`.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>

#include "common/error.hpp"
#include "daq/comedi_describe.hpp"
#include "daq/comedi_device.hpp"
#include "tests/daq/comedi_fake_support.hpp"
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq {
namespace {

using fake::Board;

TEST(ComediFake, MissingDeviceFileIsNoDeviceInComedilibsWordsWithWhatToDo) {
  fake::install(std::vector<Board>{});  // no board anywhere
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const auto e = expect_acquisition_error([&] { dev.open(); });
  EXPECT_EQ(e.kind(), ErrorKind::NoDevice);
  EXPECT_EQ(e.words(), std::strerror(ENOENT));
  EXPECT_NE(std::string(e.what()).find("/dev/comedi0"), std::string::npos);
  EXPECT_NE(e.advice().find("tunnellab devices"), std::string::npos);
  EXPECT_FALSE(dev.is_open());
}

TEST(ComediFake, PermissionDeniedTellsHowToJoinTheIocardGroup) {
  Board b;
  b.open_errno = EACCES;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const auto e = expect_acquisition_error([&] { dev.open(); });
  EXPECT_EQ(e.kind(), ErrorKind::NoPermission);
  EXPECT_EQ(e.words(), std::strerror(EACCES));
  EXPECT_NE(std::string(e.what()).find("sudo adduser $USER iocard"), std::string::npos);
}

TEST(ComediFake, DeviceFileWithoutBoardIsNoDeviceNotDeviceGone) {
  Board b;
  b.open_errno = ENODEV;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const auto e = expect_acquisition_error([&] { dev.open(); });
  EXPECT_EQ(e.kind(), ErrorKind::NoDevice);
  EXPECT_NE(e.advice().find("no board is attached"), std::string::npos);
}

TEST(ComediFake, AFileThatIsNotAComediDeviceIsSaidToBeSo) {
  // /dev/null or a serial port opens, then fails Comedi's first ioctl with ENOTTY.
  Board b;
  b.open_errno = ENOTTY;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const auto e = expect_acquisition_error([&] { dev.open(); });
  EXPECT_EQ(e.kind(), ErrorKind::NoDevice);
  EXPECT_NE(e.advice().find("not a Comedi device file"), std::string::npos) << e.advice();
  EXPECT_EQ(e.advice().find("Repeat the point"), std::string::npos) << e.advice();
}

TEST(ComediFake, BoardWithoutAnalogInputIsUnsupportedAndLeftClosed) {
  Board b;
  b.has_ai = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const auto e = expect_acquisition_error([&] { dev.open(); });
  EXPECT_EQ(e.kind(), ErrorKind::Unsupported);
  EXPECT_FALSE(dev.is_open());
  EXPECT_EQ(fake::calls().opens, fake::calls().closes);  // the handle was not leaked
}

TEST(ComediFake, InfoReportsChannelsRangesAndResolutionOf12And16BitBoards) {
  for (const lsampl_t maxdata : {4095u, 65535u}) {
    Board b;
    b.maxdata = maxdata;
    b.n_channels = 8;
    fake::install(b);
    ComediDevice dev({"/dev/comedi0", "", 2.0});
    const DeviceInfo inf = dev.info();
    EXPECT_EQ(inf.driver, "das16");
    EXPECT_EQ(inf.board, "das-16");
    EXPECT_TRUE(inf.hardware_timed);
    ASSERT_EQ(inf.channels.size(), 8u);
    EXPECT_EQ(inf.channels[7].maxdata, maxdata);
    ASSERT_EQ(inf.channels[0].ranges.size(), 2u);
    EXPECT_EQ(inf.channels[0].ranges[1].min, -5.0);
    EXPECT_EQ(inf.channels[0].ranges[1].max, 5.0);
    EXPECT_EQ(inf.channels[0].ranges[1].unit, "V");
  }
}

TEST(ComediFake, ConfigurationOutsideTheBoardIsAnInputErrorNamingTheField) {
  Board b;
  b.n_channels = 4;
  b.arefs = SDF_GROUND;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  auto field_of = [&](const AcquisitionConfig& c) {
    try {
      dev.configure(c);
    } catch (const tl::InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of(six_channels(10)), "channels");  // channels 4 and 5 do not exist
  AcquisitionConfig c = six_channels(10);
  c.channels = {0, 1, 2, 3};
  c.aref = Aref::Differential;
  EXPECT_EQ(field_of(c), "aref");
  c.aref = Aref::Ground;
  c.range = 2;
  EXPECT_EQ(field_of(c), "range");
  c.range = 0;
  c.rate_hz = -1;
  EXPECT_EQ(field_of(c), "rate_hz");
  c.rate_hz = 100;
  c.scans = 0;
  EXPECT_EQ(field_of(c), "scans");
  c.scans = 10;
  EXPECT_EQ(field_of(c), "(accepted)");
}

TEST(ComediFake, DescribeListsBoardAndSubdevicesOrSaysWhyNot) {
  Board a;
  Board b;
  b.path = "/dev/comedi1";
  b.open_errno = EACCES;
  fake::install(std::vector<Board>{a, b});
  const BoardSummary s = describe_comedi_board("/dev/comedi0");
  EXPECT_TRUE(s.error.empty());
  EXPECT_EQ(s.driver, "das16");
  ASSERT_EQ(s.subdevices.size(), 2u);
  EXPECT_EQ(s.subdevices[0].type, "analog input");
  EXPECT_EQ(s.subdevices[0].channels, 16u);
  EXPECT_EQ(s.subdevices[0].maxdata, 4095u);
  EXPECT_TRUE(s.subdevices[0].commands);
  EXPECT_EQ(s.subdevices[1].type, "digital I/O");
  EXPECT_EQ(fake::calls().opens, fake::calls().closes);

  const BoardSummary denied = describe_comedi_board("/dev/comedi1");
  EXPECT_NE(denied.error.find("iocard"), std::string::npos);
}

}  // namespace
}  // namespace tl::daq
