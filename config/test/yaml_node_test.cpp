#include "config/yaml_node.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/load_error.h"
#include "scratch_file.h"

namespace config {
namespace {

using ::testing::HasSubstr;

YamlNode parse(const std::string& text) {
  return YamlNode::load_file(test::scratch_file("f.yaml", text));
}

TEST(YamlNode, ReadsTypedValuesWithinRanges) {
  const YamlNode n = parse("a: 1.5\nb: 7\nc: hello\nd: true\nv: [1, 2, 3]\npose: {xyz: [1, 0, 0], rpy: [0, 0, 1.5707963]}\n");
  EXPECT_DOUBLE_EQ(n["a"].number(0, 2, "m"), 1.5);
  EXPECT_EQ(n["b"].integer(0, 10), 7);
  EXPECT_EQ(n["c"].string(), "hello");
  EXPECT_TRUE(n["d"].boolean());
  EXPECT_EQ(n["v"].vector3(0, 5, ""), Eigen::Vector3d(1, 2, 3));
  const Eigen::Isometry3d p = n["pose"].pose();
  EXPECT_NEAR((p * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(n.number_or("missing", 4.0, 0, 5, ""), 4.0);
}

TEST(YamlNode, ErrorsCarryFileLineAndFieldPath) {
  const YamlNode n = parse("outer:\n  inner: [1, 2, nope]\n");
  try {
    n["outer"]["inner"].numbers(3, 0, 10, "m");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.field(), "outer.inner[2]");
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.file(), HasSubstr("f.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("expected a finite number in [0, 10] m, got 'nope'"));
  }
}

TEST(YamlNode, RejectsTrailingGarbageAndIntegersThatAreNot) {
  const YamlNode n = parse("a: 1.5m\nb: 2.5\nc: yes\n");
  EXPECT_THROW(n["a"].number(0, 10, ""), LoadError);
  EXPECT_THROW(n["b"].integer(0, 10), LoadError);
  EXPECT_THROW(n["c"].boolean(), LoadError);
  EXPECT_THROW(n["missing"], LoadError);
}

}  // namespace
}  // namespace config
