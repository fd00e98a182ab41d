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

YamlNode value(const std::string& text) { return YamlNode::from_text(text, "--set test", "test"); }

// --set PATH=VALUE (sim::load_scenario): any field by the path its errors
// name, sections the file leaves out added on the way.
TEST(YamlNode, SetPathReplacesNestedFieldsAndListElementsAndAddsMissingSections) {
  const YamlNode n = parse("a: {b: 1}\nlist: [{at: 1}, {at: 2}]\nseeds: [1, 2, 3]\n");
  EXPECT_EQ(n.set_path("a.b", value("2.5"), "--set a.b=2.5"), "a.b");
  n.set_path("list[1].at", value("7"), "--set list[1].at=7");
  n.set_path("seeds[0]", value("9"), "--set seeds[0]=9");
  EXPECT_EQ(n.set_path("new.deep.key", value("true"), "--set new.deep.key=true"), "new");  // the outermost field added
  n.set_path("a.c", value("[1, 2]"), "--set a.c=[1, 2]");
  EXPECT_DOUBLE_EQ(n["a"]["b"].number(0, 10, ""), 2.5);
  EXPECT_EQ(n["list"].at(1)["at"].integer(0, 10), 7);
  EXPECT_EQ(n["list"].at(0)["at"].integer(0, 10), 1);
  EXPECT_EQ(n["seeds"].at(0).integer(0, 10), 9);
  EXPECT_EQ(n["seeds"].size(), 3u);
  EXPECT_TRUE(n["new"]["deep"]["key"].boolean());
  EXPECT_EQ(n["a"]["c"].size(), 2u);
}

TEST(YamlNode, SetPathNamesTheFlagAndThePartOfThePathThatCannotBeFollowed) {
  const YamlNode n = parse("a: {b: 1}\nlist: [1, 2]\n");
  const auto error_of = [&](const std::string& path) {
    try {
      n.set_path(path, value("1"), "--set " + path + "=1");
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of("list[2]"), HasSubstr("--set list[2]=1: field 'list[2]': expected an index below 2"));
  EXPECT_THAT(error_of("a.b.c"), HasSubstr("field 'a.b.c': expected 'a.b' to be a mapping"));
  EXPECT_THAT(error_of("a[0]"), HasSubstr("expected 'a' to be a list"));
  EXPECT_THAT(error_of("missing[0]"), HasSubstr("an element cannot be added by index"));
  for (const char* bad : {"", "a..b", "a.", "[0]", "list[x]", "list[1]b", "list[]"}) {
    EXPECT_THAT(error_of(bad), HasSubstr("expected a field path")) << bad;
  }
  EXPECT_EQ(n["a"]["b"].integer(0, 10), 1);  // nothing written by a failed set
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
TEST(FieldWithin, ThePathItselfAndWhatLiesInsideItNotANameThatMerelyStartsLikeIt) {
  EXPECT_TRUE(config::field_within("stack.viewpoint", "stack.viewpoint"));
  EXPECT_TRUE(config::field_within("stack.viewpoint.tracker.trim", "stack.viewpoint"));
  EXPECT_TRUE(config::field_within("bodies[3].shapes[0]", "bodies[3]"));
  EXPECT_FALSE(config::field_within("stack.viewpoints", "stack.viewpoint"));
  EXPECT_FALSE(config::field_within("stack", "stack.viewpoint"));
}

}  // namespace config
