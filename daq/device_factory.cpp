// The device a person names on the command line or in a session, and the Comedi boards present.
#include "daq/device_factory.hpp"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "common/error.hpp"
#ifdef TL_HAVE_COMEDI
#include "daq/comedi_describe.hpp"
#include "daq/comedi_device.hpp"
#endif

namespace tl::daq {

bool comedi_supported() {
#ifdef TL_HAVE_COMEDI
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Device> make_device(std::string_view name, const DeviceOptions& options) {
  if (name == "mock") return std::make_unique<MockTunnel>(options.mock, options.load);
  if (name.starts_with("/")) {
#ifdef TL_HAVE_COMEDI
    ComediOptions co;
    co.path = std::string(name);
    co.calibration_file = options.comedi_calibration;
    return std::make_unique<ComediDevice>(co);
#else
    throw AcquisitionError(ErrorKind::Unsupported, std::string(name), "open",
                           "this tunnellab was built without comedilib",
                           "Install libcomedi-dev and rebuild, or use --device mock");
#endif
  }
  throw tl::InputError("", 0, "device",
                       "expected 'mock' or a Comedi device file such as /dev/comedi0, got '" +
                           std::string(name) + "'");
}

std::vector<BoardSummary> list_comedi_devices(const std::string& dir) {
  std::vector<std::string> paths;
  std::error_code ec;
  const std::regex pattern("comedi[0-9]+");
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, pattern)) paths.push_back(entry.path().string());
  }
  // comedi2 before comedi10.
  std::sort(paths.begin(), paths.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  std::vector<BoardSummary> out;
  for (const auto& p : paths) {
#ifdef TL_HAVE_COMEDI
    out.push_back(describe_comedi_board(p));
#else
    BoardSummary b;
    b.path = p;
    b.error = "this tunnellab was built without comedilib: install libcomedi-dev and rebuild";
    out.push_back(std::move(b));
#endif
  }
  return out;
}

}  // namespace tl::daq
