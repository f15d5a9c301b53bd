// The thesis's .inp reader: Fortran list-directed semantics, units, and every kind of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/error.hpp"
#include "common/units.hpp"
#include "model/io/inp_reader.hpp"
#include "model/io/list_directed.hpp"
#include "tests/support/expect.hpp"

using namespace tl::model;
namespace fs = std::filesystem;

namespace {

// A minimal valid file: 5 stations of a lens, blunt bow, natural stern.
const char* kSmall =
    "small lens\n"
    "5 8 10 1 3.0 1.94 1 5.0  kn nt nx kode h rho npitch pitch\n"
    "0 1.\n"
    "2.0 0.0 0.0\n"
    "2.0 0.0 0.0\n"
    "4 0\n"
    "0 1 2 3 4\n"
    "0 0.8 1.0 0.7 0\n"
    "0 0\n";

tl::InputError error_of(const std::string& text) {
  return tl::test::error_of([&] { parse_inp(text, "bad.inp"); }, text);
}

std::string replace(const std::string& s, const std::string& from, const std::string& to) {
  return tl::test::replace_once(s, from, to);
}

}  // namespace

TEST(InpReader, ThesisSampleLoadsInFeetAndSlugs) {
  const Vehicle v = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp");
  const double ft = tl::units::kFoot;
  EXPECT_EQ(v.name, "TEST OF PROGRAM WITH model666");
  EXPECT_EQ(v.nt, 15);
  EXPECT_EQ(v.nx, 60);
  ASSERT_TRUE(v.placement.wall_height);
  EXPECT_NEAR(*v.placement.wall_height, 7 * ft, 1e-12);  // KODE = 1, H = 7.
  EXPECT_EQ(v.placement.pitch, 0.0);                     // NPITCH = 0: PITCH 10. ignored
  ASSERT_TRUE(v.density);
  EXPECT_NEAR(*v.density, 2.0 * 14.593902937206 / std::pow(ft, 3), 1e-9);  // RHO 2.0 slug/ft3
  EXPECT_NEAR(*v.density, 1030.76, 0.01);
  EXPECT_TRUE(v.pivot.isApprox(Eigen::Vector3d(12.4 * ft, 0, 0)));
  EXPECT_NEAR(*v.speed(), 1.0 * ft, 1e-15);  // VX VY VZ = 1 0 0 ft/s
  EXPECT_EQ(v.section, Section::circular);   // ICODE = 1 with a/b = 1. is the circle
  const auto& o = std::get<Offsets>(v.shape);
  ASSERT_EQ(o.x.size(), 50u);
  EXPECT_NEAR(o.x[1], 0.01583 * ft, 1e-15);
  EXPECT_NEAR(o.x.back(), 27.0 * ft, 1e-15);
  EXPECT_NEAR(o.r[24], 2.250009 * ft, 1e-15);
  EXPECT_EQ(o.bow.kind, EndCondition::Kind::vertical);        // NCL = 4
  EXPECT_EQ(o.stern.kind, EndCondition::Kind::extrapolated);  // NCR = 1
}

TEST(InpReader, LengthUnitCanBeOverridden) {
  const Vehicle ft = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp");
  const Vehicle in = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"in", "slug/ft3"});
  EXPECT_NEAR(std::get<Offsets>(in.shape).x.back(), 27 * 0.0254, 1e-15);
  EXPECT_NEAR(*in.placement.wall_height, 7 * 0.0254, 1e-15);
  EXPECT_EQ(in.length_unit, "in");
  EXPECT_EQ(*in.density, *ft.density);  // RHO keeps its own unit
  const Vehicle si = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});
  EXPECT_EQ(*si.density, 2.0);
  EXPECT_THROW(read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"furlong", "kg/m3"}),
               tl::InputError);
}

TEST(InpReader, SmallFileWithPitchWallAndEccentricity) {
  const Vehicle v =
      parse_inp(replace(kSmall, "\n0 1.\n", "\n1 0.5\n"), "small.inp", {"m", "kg/m3"});
  EXPECT_EQ(v.section, Section::elliptic);
  EXPECT_EQ(v.axis_ratio, 0.5);
  EXPECT_NEAR(v.placement.pitch, 5 * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(*v.placement.wall_height, 3.0);
  EXPECT_EQ(std::get<Offsets>(v.shape).stern.kind, EndCondition::Kind::natural);
}

TEST(InpReader, ValuesMayRunAcrossLinesWithCommasAndTheRestOfTheLastLineIsIgnored) {
  // KN..PITCH spread over three lines with commas; the words after ICODE ECC and after the
  // pivot are ignored (each READ starts anew). A trailing number is not: see
  // ADecimalCommaIsRefusedOnTheLineThatHasIt.
  const std::string text =
      "header\n"
      "5, 8,\n"
      "10 ,1 3.0\n"
      "1.94,0, 0.  and a comment\n"
      "0 1. words here\n"
      "2.0 0.0 0.0\n"
      "2.0,0.0,0.0 pivot\n"
      "4 0 0\n"
      "1 2 3\n"
      "4 0 0.8 1.0\n"
      "0.7 0 0 0\n";
  const Vehicle v = parse_inp(text, "spread.inp", {"m", "kg/m3"});
  EXPECT_EQ(v.nt, 8);
  EXPECT_EQ(v.nx, 10);
  EXPECT_EQ(*v.placement.wall_height, 3.0);
  EXPECT_EQ(v.velocity->x(), 2.0);
  EXPECT_EQ(std::get<Offsets>(v.shape).r[2], 1.0);
}

TEST(InpReader, RepeatCountsAndFortranNumberForms) {
  ListDirectedReader rd("3*1.5 2D1 .5E-1 +7 1.\n", "t");
  rd.next_record();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(rd.read_real("a"), 1.5);
  EXPECT_EQ(rd.read_real("b"), 20.0);
  EXPECT_EQ(rd.read_real("c"), 0.05);
  EXPECT_EQ(rd.read_int("d"), 7);
  EXPECT_EQ(rd.read_real("e"), 1.0);
}

TEST(InpReader, TooFewNumbersNamesTheMissingField) {
  // The file ends inside the radii: the error names R(4) and the last line.
  const auto e = error_of(replace(kSmall, "0 0.8 1.0 0.7 0\n0 0\n", "0 0.8 1.0\n"));
  EXPECT_EQ(e.field(), "R(4)");
  EXPECT_EQ(e.line(), 8);
  EXPECT_NE(std::string(e.what()).find("too few numbers"), std::string::npos);
  EXPECT_EQ(e.file(), "bad.inp");
  // Too few on a record that is not the last: the READ runs on into the next line's values,
  // as Fortran does, and then fails where a word stands for a number.
  const auto e2 = error_of(replace(kSmall, "2.0 0.0 0.0\n2.0", "2.0 0.0\n2.0"));
  EXPECT_GT(e2.line(), 0);
}

TEST(InpReader, AWordWhereANumberGoes) {
  const auto e = error_of(replace(kSmall, "5 8 10", "5 eight 10"));
  EXPECT_EQ(e.field(), "NT");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("'eight'"), std::string::npos);
  EXPECT_EQ(error_of(replace(kSmall, "0 0.8 1.0", "0 0.8 l.0")).field(), "R(3)");
  EXPECT_EQ(error_of(replace(kSmall, "1 3.0 1.94", "1 3.0 1,,94")).field(),
            "NPITCH");                                                           // a null value
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10 1", "5.0 8 10 1")).field(), "KN");  // not an integer
}

TEST(InpReader, NonIncreasingX) {
  const auto e = error_of(replace(kSmall, "0 1 2 3 4", "0 1 2 2 4"));
  EXPECT_EQ(e.field(), "X(4)");
  EXPECT_EQ(e.line(), 7);
}

TEST(InpReader, NegativeRadius) {
  const auto e = error_of(replace(kSmall, "0 0.8 1.0 0.7 0", "0 0.8 -1.0 0.7 0"));
  EXPECT_EQ(e.field(), "R(3)");
  EXPECT_EQ(e.line(), 8);
}

TEST(InpReader, KnNotMatchingTheNumbersGiven) {
  // KN too large: the R values are read as X and stop increasing.
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "6 8 10")).field(), "X(6)");
  // KN too small: X(5) lands in R(1), and numbers are left over after ESR.
  const auto small = error_of(replace(kSmall, "5 8 10", "4 8 10"));
  EXPECT_TRUE(small.field() == "R(1)" || small.field() == "KN") << small.what();
  // KN too small but the shifted list happens to look closed: the leftover numbers catch it.
  const std::string shifted =
      "h\n3 8 10 1 3.0 1.94 0 0\n0 1.\n1 0 0\n1 0 0\n4 0\n0 1 2\n0 1 0\n0 0 5 6\n";
  EXPECT_EQ(error_of(shifted).field(), "KN");
}

TEST(InpReader, NtBelowThreeAndZeroPanels) {
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "5 2 10")).field(), "NT");
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "5 0 10")).field(), "NT");
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "5 8 0")).field(), "NX");
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "5 8 -3")).field(), "NX");
  EXPECT_EQ(error_of(replace(kSmall, "5 8 10", "5 2000 5000")).field(), "NX");  // 1e7 panels
}

TEST(InpReader, NanAndInfinityAreRefused) {
  for (const char* bad : {"nan", "NaN", "inf", "-Infinity", "1e999"}) {
    const auto e = error_of(replace(kSmall, "0 0.8 1.0", std::string("0 0.8 ") + bad));
    EXPECT_EQ(e.field(), "R(3)") << bad;
    EXPECT_EQ(e.line(), 8) << bad;
  }
  EXPECT_EQ(error_of(replace(kSmall, "1 3.0 1.94", "1 nan 1.94")).field(), "H");
}

TEST(InpReader, OtherOutOfRangeFields) {
  EXPECT_EQ(error_of(replace(kSmall, "10 1 3.0", "10 2 3.0")).field(), "KODE");
  EXPECT_EQ(error_of(replace(kSmall, "10 1 3.0", "10 1 -3.0")).field(), "H");
  EXPECT_EQ(error_of(replace(kSmall, "3.0 1.94", "3.0 0")).field(), "RHO");
  EXPECT_EQ(error_of(replace(kSmall, "1 5.0", "1 95.0")).field(), "PITCH");
  EXPECT_EQ(error_of(replace(kSmall, "\n0 1.\n", "\n2 1.\n")).field(), "ICODE");
  EXPECT_EQ(error_of(replace(kSmall, "\n0 1.\n", "\n1 0.\n")).field(), "ECCENTRICITY");
  EXPECT_EQ(error_of(replace(kSmall, "4 0\n", "3 0\n")).field(), "NCL");
  EXPECT_EQ(error_of(replace(kSmall, "4 0\n", "4 7\n")).field(), "NCR");
  EXPECT_EQ(error_of(replace(replace(kSmall, "4 0\n", "2 0\n"), "\n0 0\n", "\n95 0\n")).field(),
            "ESL");
  EXPECT_EQ(error_of(replace(kSmall, "0 0.8 1.0 0.7 0", "0.1 0.8 1.0 0.7 0")).field(), "R(1)");
}

TEST(InpReader, ZeroOrNonFiniteOnsetSpeedNamesItsLine) {
  // READ 4 (VX VY VZ) is line 4 of kSmall; a negative VX is the thesis's body moving bow first.
  for (const char* bad : {"0.0 0.0 0.0", "0 0 0", "1e200 1e200 1e200"}) {
    const auto e =
        error_of(replace(kSmall, "\n2.0 0.0 0.0\n2.0", std::string("\n") + bad + "\n2.0"));
    EXPECT_EQ(e.field(), "VX VY VZ") << bad;
    EXPECT_EQ(e.line(), 4) << bad;
    EXPECT_NE(std::string(e.what()).find("bad.inp:4: VX VY VZ: the onset speed"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(parse_inp(replace(kSmall, "\n2.0 0.0 0.0\n2.0", "\n-2.0 0.0 0.0\n2.0"), "a.inp"));
}

TEST(InpReader, WithAWallTheOnsetFlowMustBeParallelToIt) {
  // kSmall has KODE = 1: a component towards the wall would flow through the image plane.
  const auto e = error_of(replace(kSmall, "\n2.0 0.0 0.0\n2.0", "\n0.0 0.0 1.0\n2.0"));
  EXPECT_EQ(e.field(), "VZ");
  EXPECT_EQ(e.line(), 4);
  // Across the body (VY), still parallel to the wall, is kept as given.
  const Vehicle v = parse_inp(replace(kSmall, "\n2.0 0.0 0.0\n2.0", "\n0.0 1.0 0.0\n2.0"), "a.inp");
  EXPECT_NEAR(v.velocity->y(), 0.3048, 1e-15);
  // No wall (KODE = 0): any direction is a stream the unbounded problem can take.
  const std::string unbounded = replace(kSmall, "10 1 3.0", "10 0 3.0");
  EXPECT_NO_THROW(
      parse_inp(replace(unbounded, "\n2.0 0.0 0.0\n2.0", "\n0.0 0.0 1.0\n2.0"), "u.inp"));
  // ... until a wall is added afterwards (the command line's --height): validate() refuses it,
  // still naming the file's line.
  Vehicle w = parse_inp(replace(unbounded, "\n2.0 0.0 0.0\n2.0", "\n0.0 0.0 1.0\n2.0"), "u.inp");
  w.placement.wall_height = 3.0;
  try {
    validate(w);
    FAIL() << "VZ with a wall was accepted";
  } catch (const tl::InputError& err) {
    EXPECT_EQ(err.field(), "VZ");
    EXPECT_EQ(err.line(), 4);
    EXPECT_EQ(err.file(), "u.inp");
  }
}

TEST(InpReader, AnEllipticSectionThatCannotBeCutIntoNtChordsNamesNt) {
  // 8 around a 10:1 flat section cut well; 6 cannot follow it (see test_panelizer.cpp).
  EXPECT_NO_THROW(parse_inp(replace(kSmall, "\n0 1.\n", "\n1 0.1\n"), "a.inp"));
  const auto e = error_of(replace(replace(kSmall, "\n0 1.\n", "\n1 0.1\n"), "5 8 10", "5 6 10"));
  EXPECT_EQ(e.field(), "NT");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("use 8 panels around"), std::string::npos) << e.what();
}

TEST(InpReader, EmptyBinaryAndHugeFilesAreRefused) {
  EXPECT_NE(std::string(error_of("").what()).find("empty"), std::string::npos);
  EXPECT_NE(std::string(error_of(" \n\n  \n").what()).find("empty"), std::string::npos);
  const auto header_only = error_of("just a header\n");
  EXPECT_EQ(header_only.field(), "KN");

  // Per process: other checkouts on this machine run the same test at the same time.
  const fs::path dir =
      fs::temp_directory_path() / ("tl_inp_reader_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path bin = dir / "binary.inp";
  {
    std::ofstream out(bin, std::ios::binary);
    const char bytes[] = {'\x7f', 'E', 'L', 'F', '\0', '\1', '\2', '\n', '5'};
    out.write(bytes, sizeof bytes);
  }
  try {
    read_inp(bin.string());
    ADD_FAILURE() << "binary file accepted";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("binary"), std::string::npos);
    EXPECT_EQ(e.file(), bin.string());
  }
  const fs::path huge = dir / "huge.inp";
  {
    std::ofstream out(huge, std::ios::binary);
    out << kSmall;
  }
  fs::resize_file(huge, kMaxInputFileBytes + 10);  // sparse: costs no disk
  try {
    read_inp(huge.string());
    ADD_FAILURE() << "huge file accepted";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes"), std::string::npos);
  }
  EXPECT_THROW(read_inp((dir / "missing.inp").string()), tl::InputError);
  EXPECT_THROW(read_inp(dir.string()), tl::InputError);  // a folder
  fs::remove_all(dir);
}

TEST(InpReader, LargeButValidListIsReadQuickly) {
  // 20000 stations on a semicircle: the reader scales linearly (this takes milliseconds).
  std::string text = "big\n20000 8 10 0 0 1.94 0 0\n0 1.\n1 0 0\n1 0 0\n4 4\n";
  for (int i = 0; i < 20000; ++i) text += std::to_string(i * 1e-4) + (i % 10 == 9 ? "\n" : " ");
  for (int i = 0; i < 20000; ++i) {
    const double x = i * 1e-4, c = 0.99990 / 2;
    const double r =
        (i == 0 || i == 19999) ? 0.0 : std::sqrt(std::max(0.0, c * c - (x - c) * (x - c)));
    text += std::to_string(r) + (i % 10 == 9 ? "\n" : " ");
  }
  text += "0 0\n";
  const Vehicle v = parse_inp(text, "big.inp", {"m", "kg/m3"});
  EXPECT_EQ(std::get<Offsets>(v.shape).x.size(), 20000u);
}

// A Latin-1 title broke `mesh --json` and `predict --json` after the prediction was computed,
// and a UTF-8 byte-order mark stayed in the name (issue 18): names are decoded at the reader.
TEST(InpReader, ANonUtf8TitleIsDecodedAndAByteOrderMarkDropped) {
  const std::string latin1 = replace(kSmall, "small lens", "V\xE9hicule \xB0");
  EXPECT_EQ(parse_inp(latin1, "latin1.inp").name, "V\u00E9hicule \u00B0");
  EXPECT_EQ(parse_inp("\xEF\xBB\xBF" + std::string(kSmall), "bom.inp").name, "small lens");
  const std::string utf8 = replace(kSmall, "small lens", "V\u00E9hicule \u2013 \u00B0");
  EXPECT_EQ(parse_inp(utf8, "utf8.inp").name, "V\u00E9hicule \u2013 \u00B0");
}

// "12,4 0,0 0,0" is six values to Fortran; the pivot became (12, 4, 0), outside the hull, with
// no word said (issue 18). Numbers left before a comment are refused, words after are not.
TEST(InpReader, ADecimalCommaIsRefusedOnTheLineThatHasIt) {
  const tl::InputError pivot = error_of(replace(kSmall, "2.0 0.0 0.0\n4 0", "2,0 0,0 0,0\n4 0"));
  EXPECT_EQ(pivot.line(), 5);
  EXPECT_EQ(pivot.field(), "CX CY CZ");
  EXPECT_THAT(pivot.what(), ::testing::HasSubstr("3 more number(s)"));
  EXPECT_THAT(pivot.what(), ::testing::HasSubstr("decimal comma"));
  // A comma inside a line's values shifts them: here NPITCH reads 94, refused on the same line.
  const tl::InputError rho = error_of(replace(kSmall, "3.0 1.94 1 5.0", "3.0 1,94 1 5.0"));
  EXPECT_EQ(rho.line(), 2);
  const tl::InputError vel = error_of(replace(kSmall, "2.0 0.0 0.0\n2.0", "2.0 0.0 0.0 99.0\n2.0"));
  EXPECT_EQ(vel.line(), 4);
  EXPECT_EQ(vel.field(), "VX VY VZ");
  EXPECT_NO_THROW(parse_inp(replace(kSmall, "2.0 0.0 0.0\n4 0", "2.0 0.0 0.0  pivot 2 ft aft\n4 0"),
                            "commented.inp"));
}

TEST(InpReader, APivotOffThePlaneOfSymmetryOrOutsideTheHullIsRefused) {
  const tl::InputError off = error_of(replace(kSmall, "2.0 0.0 0.0\n4 0", "2.0 0.5 0.0\n4 0"));
  EXPECT_EQ(off.field(), "pivot");
  EXPECT_EQ(off.line(), 5);
  EXPECT_THAT(off.what(), ::testing::HasSubstr("plane of symmetry"));
  const tl::InputError aft = error_of(replace(kSmall, "2.0 0.0 0.0\n4 0", "4.5 0.0 0.0\n4 0"));
  EXPECT_THAT(aft.what(), ::testing::HasSubstr("outside the hull, which runs from x = 0 to 4 ft"));
  const tl::InputError above = error_of(replace(kSmall, "2.0 0.0 0.0\n4 0", "2.0 0.0 1.5\n4 0"));
  EXPECT_THAT(above.what(), ::testing::HasSubstr("radius at most 1 ft"));
  // Off the axis but inside the hull (a balance below the axis) is a real rig.
  EXPECT_NO_THROW(parse_inp(replace(kSmall, "2.0 0.0 0.0\n4 0", "2.0 0.0 -0.5\n4 0"), "low.inp"));
}
