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

TEST(Text, CountedNounsArePluralUnlessOne) {
  EXPECT_EQ(counted(1, "obstacle"), "1 obstacle");
  EXPECT_EQ(counted(0, "thread"), "0 threads");
  EXPECT_EQ(counted(3, "table"), "3 tables");
  EXPECT_EQ(counted(2, "temporary file"), "2 temporary files");
  EXPECT_EQ(counted(2, "box", "boxes"), "2 boxes");
}

TEST(Text, ClosestMatchGuessesTyposOnly) {
  const std::vector<std::string> keys = {"name", "objects", "obstacles", "planner", "support"};
  EXPECT_EQ(closestMatch("planer", keys), "planner");   // a letter left out
  EXPECT_EQ(closestMatch("obejcts", keys), "objects");  // two swapped
  EXPECT_EQ(closestMatch("nmae", keys), "name");
  EXPECT_EQ(closestMatch("colour", keys), std::nullopt);  // not a typo of any
  EXPECT_EQ(closestMatch("name", keys), std::nullopt);    // itself is no guess
  EXPECT_EQ(closestMatch("", keys), std::nullopt);
  EXPECT_EQ(closestMatch("cluter_grasp", {"clutter_grasp", "push_grasp", "static_grasp"}),
            "clutter_grasp");
}

}  // namespace
}  // namespace clutterplan
