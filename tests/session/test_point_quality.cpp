// Clipped points: flagged from a single sample at an end of the scale, stored and read back,
// reduced without an uncertainty, and judged by the run's clip watch.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/reduction.hpp"
#include "session/clipping.hpp"
#include "session/records.hpp"
#include "session_fixtures.hpp"

namespace tl::session {
namespace {

// Six channels of a 12-bit ±10 V converter, 10 scans at mid-scale, and `clipped_sample` at the
// top of channel 2's scale (4095) when asked.
daq::Point six_channel_point(bool clipped_sample) {
  daq::Point p;
  p.channels = {0, 1, 2, 3, 4, 5};
  p.ranges.assign(6, daq::RangeInfo{});
  p.maxdata.assign(6, 4095);
  p.scans = 10;
  for (std::size_t s = 0; s < p.scans; ++s)
    for (int k = 0; k < 6; ++k) {
      const std::uint32_t count = 2048 + static_cast<std::uint32_t>((s + k) % 3);
      p.raw.push_back(count);
      p.volts.push_back(-10.0 + 20.0 * count / 4095.0);
    }
  if (clipped_sample) {
    p.raw[7 * 6 + 2] = 4095;
    p.volts[7 * 6 + 2] = 10.0;
  }
  p.stats = daq::summarize(p);
  return p;
}

class PointQuality : public testing::SessionFixture {};

TEST_F(PointQuality, OneClippedSampleFlagsThePointAndTheFlagIsStoredAndReadBack) {
  const db::PointRecord clipped = point_record(six_channel_point(true), db::PointKind::Measurement);
  EXPECT_EQ(clipped.quality, db::PointQuality::Clipped);
  EXPECT_EQ(clipped.clipped, (std::vector<int>{0, 0, 1, 0, 0, 0}));
  const db::PointRecord clean = point_record(six_channel_point(false), db::PointKind::Measurement);
  EXPECT_EQ(clean.quality, db::PointQuality::Ok);
  EXPECT_EQ(clean.clipped, (std::vector<int>(6, 0)));

  db::Store store = open_store();
  db::RunRecord session;
  session.kind = db::RunKind::Calibration;  // a run without a vehicle (schema 6)
  const db::Id run = store.begin_run(session);
  db::PointRecord a = clipped, b = clean;
  a.run_id = b.run_id = run;
  a.sequence = 1;
  b.sequence = 2;
  store.add_point(a);
  store.add_point(b);
  const auto back = store.points(run, false);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].quality, db::PointQuality::Clipped);
  EXPECT_EQ(back[0].clipped, (std::vector<int>{0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(back[1].quality, db::PointQuality::Ok);
  EXPECT_EQ(store.run(run)->kind, db::RunKind::Calibration);
  EXPECT_EQ(store.run(run)->vehicle_id, 0);

  // A point that claims to be clean while it has clipped samples is refused by the store.
  db::PointRecord lie = clipped;
  lie.run_id = run;
  lie.sequence = 3;
  lie.quality = db::PointQuality::Ok;
  EXPECT_THROW(store.add_point(lie), tl::StorageError);
}

TEST_F(PointQuality, AClippedPointsReductionHasNoUncertaintyNeverATinyOne) {
  calibration::ReducedPoint r;
  r.cs = {0.0116, 1e-4};
  r.cm = {0.002, 1e-5};
  r.load_sigma.setConstant(1e-3);
  const db::ReductionRecord ok = reduction_record(r, 6.0, 998.2, db::PointQuality::Ok);
  EXPECT_DOUBLE_EQ(ok.u_cs, 1e-4);
  const db::ReductionRecord bad = reduction_record(r, 6.0, 998.2, db::PointQuality::Clipped);
  EXPECT_DOUBLE_EQ(bad.cs, 0.0116);  // the value is what the counts give ...
  EXPECT_TRUE(std::isnan(bad.u_cs));  // ... its uncertainty unknown
  EXPECT_TRUE(std::isnan(bad.u_cm));
  EXPECT_TRUE(std::isnan(bad.u_loads(2)));
  EXPECT_NE(bad.notes.find("clipped"), std::string::npos);
}

TEST(ClipWatch, StopsWhenMostOfAtLeastThreePointsClipNotForOne) {
  ClipWatch one_knock;
  one_knock.add(six_channel_point(true));
  one_knock.add(six_channel_point(false));
  one_knock.add(six_channel_point(false));
  one_knock.add(six_channel_point(false));
  EXPECT_FALSE(one_knock.most_clip());

  ClipWatch all;
  all.add(six_channel_point(true));
  all.add(six_channel_point(true));
  EXPECT_FALSE(all.most_clip());  // two points are not yet a run
  all.add(six_channel_point(true));
  EXPECT_TRUE(all.most_clip());
  EXPECT_EQ(all.channels_text(), "load cell 3: 3 of 30 samples");

  ClipContext c;
  c.calibrated << 100, 100, 200, 10, 20, 10;
  c.predicted << 5, 0, 12000, 0, -300, 0;
  c.vehicle = "CSDL full scale";
  c.length_m = 8.23;
  c.diameter_m = 0.8;
  c.units.force = *units::find_unit(units::Quantity::Force, "N");
  c.units.length = *units::find_unit(units::Quantity::Length, "m");
  const std::string why = clipping_stop_reason(all, c);
  EXPECT_NE(why.find("3 of the first 3 points clipped"), std::string::npos) << why;
  EXPECT_NE(why.find("calibrated up to |Fz| 200 N"), std::string::npos) << why;  // 60x, the worst
  EXPECT_NE(why.find("12000 N"), std::string::npos) << why;
  EXPECT_NE(why.find("8.23 m long"), std::string::npos) << why;
  // The same in the thesis's units: 200 N is 44.96 lbf, 8.23 m is 324.0 in (3 digits: 324).
  c.units = units::LabUnits{};
  const std::string thesis = clipping_stop_reason(all, c);
  EXPECT_NE(thesis.find("calibrated up to |Fz| 45 lbf"), std::string::npos) << thesis;
  EXPECT_NE(thesis.find("324 in long"), std::string::npos) << thesis;
}

}  // namespace
}  // namespace tl::session
