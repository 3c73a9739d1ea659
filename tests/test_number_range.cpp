// The documented ranges: their messages, their text, and the README's table of them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "number_range.hpp"

namespace kinelab::test {
namespace {

TEST(NumberRange, ProblemsSayTheRangeAndTheValue) {
  EXPECT_EQ(rangeProblem(ranges::kDt, 0.001), "");
  EXPECT_EQ(rangeProblem(ranges::kDt, 1.0), "");
  EXPECT_EQ(rangeProblem(ranges::kDt, 0.0), "must lie in (0, 1] s, got 0 s");
  EXPECT_EQ(rangeProblem(ranges::kDt, 5.0), "must lie in (0, 1] s, got 5 s");
  EXPECT_EQ(rangeProblem(ranges::kDt, NAN), "must lie in (0, 1] s, got nan s");
  EXPECT_EQ(rangeProblem(ranges::kIkIterations, 2e9), "must be from 1 to 100,000, got 2e+09");
  EXPECT_EQ(rangeProblem(ranges::kIkIterations, 2.5), "must be a whole number from 1 to 100,000, got 2.5");
  EXPECT_EQ(rangeProblem(ranges::kLength, -1000.0), "");
  EXPECT_EQ(rangeProblem(ranges::kLength, 1e308), "must lie in [-1000, 1000] m, got 1e+308 m");
}

TEST(NumberRange, NumbersPrintShortAndExact) {
  EXPECT_EQ(numberText(0.001), "0.001");
  EXPECT_EQ(numberText(3600.0), "3600");
  EXPECT_EQ(numberText(4e10), "4e+10");
  EXPECT_EQ(numberText(0.1 + 0.2), "0.30000000000000004");  // shortest that reads back the same
  EXPECT_EQ(countText(50'000'000), "50,000,000");
  EXPECT_EQ(countText(-1234), "-1,234");
  EXPECT_EQ(countText(999), "999");
  EXPECT_EQ(countText(2.5), "2.5");
}

TEST(NumberRange, OneParserReadsNumbersForFilesAndTheCommandLine) {
  EXPECT_EQ(parseNumber("+1.5"), 1.5);
  EXPECT_EQ(parseNumber("-2.5e-3"), -2.5e-3);
  EXPECT_EQ(parseNumber("1e999"), INFINITY);  // out of range: infinite, for the finiteness check to name
  EXPECT_EQ(parseNumber("-1e999"), -INFINITY);
  EXPECT_EQ(parseNumber("1e-400"), 0.0);  // an underflow is the nearest double, zero
  EXPECT_FALSE(parseNumber("0x10"));
  EXPECT_FALSE(parseNumber("1.5 m"));
  EXPECT_FALSE(parseNumber(" 1"));
  EXPECT_FALSE(parseNumber(""));
  EXPECT_FALSE(parseNumber("+"));
}

TEST(NumberRange, TheReadmeListsEveryRangeAsTheCodeHasIt) {
  std::ifstream in(KINELAB_README);
  std::stringstream readme;
  readme << in.rdbuf();
  ASSERT_FALSE(readme.str().empty()) << KINELAB_README;
  for (const NumberRange* range : ranges::kAll) {
    const std::string row = std::string("| ") + range->what + " | " + rangeText(*range) + " | " + range->where + " |\n";
    EXPECT_NE(readme.str().find(row), std::string::npos) << "README.md lacks the row\n" << row;
  }
}

}  // namespace
}  // namespace kinelab::test
