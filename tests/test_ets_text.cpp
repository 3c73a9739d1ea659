// The ETS entry scanner: every form the robot file format documents, precise reasons for the rest,
// and no length or nesting that can crash it (the regex it replaced overflowed the stack at ~30 kB).
#include <gtest/gtest.h>

#include "ets_text.hpp"
#include "robot_file.hpp"
#include "test_support.hpp"
#include "text_file.hpp"

namespace kinelab::test {
namespace {

TEST(EtsText, ReadsConstantsJointsAndOffsets) {
  const EtsParse rz = parseEtsFactor("Rz(q1)");
  ASSERT_TRUE(rz.factor);
  EXPECT_TRUE(rz.factor->rotation);
  EXPECT_EQ(rz.factor->axis, Axis::Z);
  EXPECT_EQ(rz.factor->joint, "q1");
  EXPECT_EQ(rz.factor->value, 0.0);

  const EtsParse tx = parseEtsFactor("  tx ( -2.5e-3 )  ");
  ASSERT_TRUE(tx.factor);
  EXPECT_FALSE(tx.factor->rotation);
  EXPECT_EQ(tx.factor->axis, Axis::X);
  EXPECT_TRUE(tx.factor->joint.empty());
  EXPECT_EQ(tx.factor->value, -2.5e-3);

  const EtsParse offset = parseEtsFactor("ry(theta_2 - 90)");
  ASSERT_TRUE(offset.factor);
  EXPECT_EQ(offset.factor->axis, Axis::Y);
  EXPECT_EQ(offset.factor->joint, "theta_2");
  EXPECT_EQ(offset.factor->value, -90.0);
  EXPECT_EQ(parseEtsFactor("Tz(d3 + 1e+2)").factor->value, 100.0);
}

TEST(EtsText, SaysWhatIsWrongAndWhere) {
  EXPECT_EQ(parseEtsFactor("Qz(q1)").problem, "expected R (rotation) or t (translation) at character 1");
  EXPECT_EQ(parseEtsFactor("Rw(q1)").problem, "expected an axis x, y or z at character 2");
  EXPECT_EQ(parseEtsFactor("Rz q1").problem, "expected '(' at character 4");
  EXPECT_EQ(parseEtsFactor("Rz(q1").problem, "expected ')' or + or - and an offset at the end");
  EXPECT_EQ(parseEtsFactor("Rz(q1 + )").problem, "expected a number at character 9");
  EXPECT_EQ(parseEtsFactor("tx(0.5.1)").problem, "expected a number at character 4");
  EXPECT_EQ(parseEtsFactor("tx(1e999)").problem, "the number must be finite at character 4");
  EXPECT_EQ(parseEtsFactor("tx(0.5) ty(1)").problem, "nothing may follow ')' at character 9");
  EXPECT_EQ(parseEtsFactor("Rz((q1))").problem, "expected a number at character 4");
  EXPECT_EQ(parseEtsFactor("").problem, "expected R (rotation) or t (translation) at the end");
}

TEST(EtsText, NoLengthOrNestingCrashesIt) {
  for (const std::size_t length : {1000u, 100000u, 4000000u}) {
    EXPECT_FALSE(parseEtsFactor("Rz(" + std::string(length, '(') + ")").factor);
    EXPECT_FALSE(parseEtsFactor("Rz(q1 " + std::string(length, ' ') + "+ 1").factor);
    EXPECT_FALSE(parseEtsFactor("tx(" + std::string(length, '1') + "x)").factor);
    const EtsParse name = parseEtsFactor("Rz(" + std::string(length, 'q') + ")");
    ASSERT_TRUE(name.factor);
    EXPECT_EQ(name.factor->joint.size(), length);
  }
}

TEST(EtsText, ARobotFileWithAHugeEntrySaysSoInAFewWords) {
  const std::string text = readTextFile(dataFile("offset-arm-ets.yaml"));
  const std::string entry = "Rz(a " + std::string(60000, '+') + ")";
  const std::string broken = replacedIn(text, "\"Rz(a + 15)\"", "\"" + entry + "\"");
  const std::string message =
      fileErrorOf([](const std::string& t, const std::string& f) { parseRobotFile(t, f); }, broken, "e.yaml");
  EXPECT_CONTAINS(message, "is not an elementary transform like Rz(q1)");
  EXPECT_CONTAINS(message, "(60006 characters)");
  EXPECT_LT(message.size(), 300u);
}

}  // namespace
}  // namespace kinelab::test
