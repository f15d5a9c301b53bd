// The panel count "NTxNX" as typed on a command line (tunnellab plot --panels, predict, sweep).
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "model/geometry/panel_count.hpp"

namespace tl::model {
namespace {

TEST(ParsePanelCount, AcceptsNtByNxAndNamesTheOptionOtherwise) {
  EXPECT_EQ(parse_panel_count("24x40").along, 40);
  EXPECT_EQ(parse_panel_count("24\u00d740").around, 24);
  EXPECT_THROW(parse_panel_count("24x"), InputError);
  EXPECT_THROW(parse_panel_count("0x40"), InputError);
  EXPECT_THROW(parse_panel_count("24x40x2"), InputError);
}

}  // namespace
}  // namespace tl::model
