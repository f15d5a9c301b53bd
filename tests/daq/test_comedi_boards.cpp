// The Comedi device against the fake's DAS-16, NI E-series and cb_pcidas boards: what each real
// board does to a point (scan rate, channel list, delivery, detachment, calibration).
#include <gtest/gtest.h>

namespace tl::daq {
namespace {
}  // namespace
}  // namespace tl::daq
