// Bytes from users' files as UTF-8: valid text kept, Windows-1252/Latin-1 decoded, BOM dropped.
#include "common/text_encoding.hpp"

#include <gtest/gtest.h>

namespace tl {
namespace {

TEST(TextEncoding, ValidUtf8IsKeptByteForByte) {
  const std::string text = "Cs \u00B1 u, \u2264 5 %, \U0001F30A";
  EXPECT_EQ(as_utf8(text), text);
  EXPECT_EQ(as_utf8(""), "");
}

TEST(TextEncoding, Latin1AndWindows1252BytesAreDecoded) {
  EXPECT_EQ(as_utf8("V\xE9hicule \xB0"), "V\u00E9hicule \u00B0");  // Latin-1 é, °
  EXPECT_EQ(as_utf8("\x80 \x96 \x93x\x94"), "\u20AC \u2013 \u201Cx\u201D");  // € – “x”
  EXPECT_EQ(as_utf8("\x81"), "\uFFFD");  // unassigned in Windows-1252
}

TEST(TextEncoding, MalformedSequencesAreReadByteByByte) {
  EXPECT_EQ(as_utf8("\xC0\xAF"), "\u00C0\u00AF");              // overlong '/'
  EXPECT_EQ(as_utf8("\xED\xA0\x80"), "\u00ED\u00A0\u20AC");     // a UTF-16 surrogate
  EXPECT_EQ(as_utf8("a\xE2\x82"), "a\u00E2\u201A");            // truncated at the end
  EXPECT_EQ(as_utf8("\xF4\x90\x80\x80"), "\u00F4\uFFFD\u20AC\u20AC");  // above U+10FFFF
}

TEST(TextEncoding, OnlyALeadingByteOrderMarkIsDropped) {
  EXPECT_EQ(without_bom("\xEF\xBB\xBFname"), "name");
  EXPECT_EQ(without_bom("name\xEF\xBB\xBF"), "name\xEF\xBB\xBF");
  EXPECT_EQ(without_bom("\xEF\xBB"), "\xEF\xBB");
}

}  // namespace
}  // namespace tl
