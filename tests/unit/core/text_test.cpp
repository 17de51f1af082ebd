#include "clutterplan/core/text.hpp"

#include <gtest/gtest.h>

namespace clutterplan {
namespace {

TEST(Text, Utf8WithoutControlCharactersIsText) {
  EXPECT_FALSE(textProblem("juice_box"));
  EXPECT_FALSE(textProblem("Müsli-Schachtel 🥣"));
  EXPECT_EQ(textProblem("a\x01"
                        "b")
                .value_or(""),
            "a control character (U+0001) at byte 1");
  EXPECT_EQ(textProblem("ab\r").value_or(""), "a control character (U+000D) at byte 2");
  EXPECT_EQ(textProblem("\xff\xfe").value_or(""), "byte 0 is not valid UTF-8");
  EXPECT_EQ(textProblem("ok\xc3").value_or(""), "byte 2 is not valid UTF-8");        // cut short
  EXPECT_EQ(textProblem("\xc0\xaf").value_or(""), "byte 0 is not valid UTF-8");      // overlong
  EXPECT_EQ(textProblem("\xed\xa0\x80").value_or(""), "byte 0 is not valid UTF-8");  // surrogate
}

TEST(Text, PrintableEscapesWhatWouldBreakALine) {
  EXPECT_EQ(printable("plain Müsli"), "plain Müsli");
  EXPECT_EQ(printable("a\r\nb\tc"), "a\\r\\nb\\tc");
  EXPECT_EQ(printable("\x01\x7f\xff"), "\\x01\\x7F\\xFF");
}

}  // namespace
}  // namespace clutterplan
