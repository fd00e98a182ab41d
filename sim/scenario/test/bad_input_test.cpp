// Every class of bad input gets a config::LoadError naming the file, the line or
// field, and what was expected; never a crash or a silently empty model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/articulation.h"
#include "config/load_error.h"
#include "sim/robot_model.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "sim/world_model.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

using test::expect_load_error;

const char* kGoodLink = R"(<link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";

std::string robot_xml(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "\n</robot>\n"; }

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("input");
    test::write_file(dir_, "package.xml", "<package><name>testpkg</name></package>");
    resolver_ = PackageResolver({dir_.parent_path()});
  }
  std::filesystem::path file(const std::string& name, const std::string& text) { return test::write_file(dir_, name, text); }
  config::LoadError urdf_error(const std::string& text) {
    const auto path = file("r.urdf", text);
    return expect_load_error([&] { load_urdf(path, resolver_); });
  }
  config::LoadError world_error(const std::string& text) {
    const auto path = file("w.yaml", text);
    return expect_load_error([&] { load_world(path, resolver_); });
  }
  std::filesystem::path dir_;
  PackageResolver resolver_;
};

TEST_F(BadInput, MalformedXmlNamesTheLine) {
  const config::LoadError e = urdf_error("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_THAT(e.what(), AllOf(HasSubstr("r.urdf:"), HasSubstr("malformed XML")));
  EXPECT_GT(e.line(), 0);
}

TEST_F(BadInput, MalformedYamlNamesTheLine) {
  const config::LoadError e = world_error("name: w\nbodies:\n  - name: [unclosed\n");
  EXPECT_THAT(e.what(), AllOf(HasSubstr("w.yaml:"), HasSubstr("malformed YAML")));
  EXPECT_GT(e.line(), 0);
}

TEST_F(BadInput, UnknownFieldIsNamedWithTheAllowedOnes) {
  const config::LoadError e = world_error("name: w\nfloor: {size: [2, 2], colour: red}\n");
  EXPECT_EQ(e.field(), "floor.colour");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown field"), HasSubstr("material")));
}

TEST_F(BadInput, JointNamingAMissingLink) {
  const config::LoadError e = urdf_error(robot_xml(std::string(kGoodLink) +
                                           "\n<joint name=\"j\" type=\"fixed\">\n  <parent link=\"base\"/>\n  <child link=\"ghost\"/>\n</joint>"));
  EXPECT_THAT(e.what(), AllOf(HasSubstr("joint 'j'"), HasSubstr("child link 'ghost' does not exist")));
  EXPECT_EQ(e.line(), 6);
}

TEST_F(BadInput, MissingMesh) {
  const config::LoadError e = urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="meshes/none.stl"/></geometry></visual></link>)"));
  EXPECT_THAT(e.what(), AllOf(HasSubstr("link 'base' visual 0"), HasSubstr("none.stl"), HasSubstr("does not exist")));
  EXPECT_EQ(e.line(), 3);
}

TEST_F(BadInput, FileThatIsNotAMesh) {
  file("meshes/fake.stl", "this is a shopping list, not a mesh\n");
  const config::LoadError e = urdf_error(robot_xml(R"(<link name="base"><collision><geometry><mesh filename="meshes/fake.stl"/></geometry></collision></link>)"));
  EXPECT_THAT(e.what(), AllOf(HasSubstr("link 'base' collision 0"), HasSubstr("fake.stl")));
}

TEST_F(BadInput, BinaryGarbageAsAMesh) {
  std::string bytes(4096, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 7919u) % 251u);
  file("meshes/noise.dae", bytes);
  const config::LoadError e = urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="meshes/noise.dae"/></geometry></visual></link>)"));
  EXPECT_THAT(e.what(), HasSubstr("noise.dae"));
}

TEST_F(BadInput, EmptyMesh) {
  file("meshes/empty.obj", "");
  const config::LoadError e = urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="meshes/empty.obj"/></geometry></visual></link>)"));
  EXPECT_THAT(e.what(), AllOf(HasSubstr("empty.obj"), HasSubstr("empty")));
}

TEST_F(BadInput, NanInfiniteNegativeAndAbsurdNumbers) {
  EXPECT_THAT(world_error("name: w\nfloor: {size: [.nan, 2]}\n").what(), AllOf(HasSubstr("floor.size[0]"), HasSubstr("finite number")));
  EXPECT_THAT(world_error("name: w\nfloor: {size: [2, .inf]}\n").what(), AllOf(HasSubstr("floor.size[1]"), HasSubstr("finite number")));
  EXPECT_THAT(world_error("name: w\nfloor: {size: [-2, 2]}\n").what(), AllOf(HasSubstr("floor.size[0]"), HasSubstr("[0.0001, 1000] m")));
  EXPECT_THAT(world_error("name: w\nbodies:\n  - {name: can, mass: 1e9, shapes: [{sphere: 0.1}]}\n").what(),
              AllOf(HasSubstr("bodies[0].mass"), HasSubstr("kg")));
  EXPECT_THAT(world_error("name: w\nbodies:\n  - {name: can, mass: 1, shapes: [{box: [1, 2]}]}\n").what(),
              AllOf(HasSubstr("bodies[0].shapes[0].box"), HasSubstr("sequence of 3 numbers")));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><collision><geometry><box size="1 nan 1"/></geometry></collision></link>)")).what(),
              AllOf(HasSubstr("r.urdf:3"), HasSubstr("link 'base' collision 0"), HasSubstr("[nan]")));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><collision><geometry><box size="1 -1 1"/></geometry></collision></link>)")).what(),
              AllOf(HasSubstr("link 'base' collision 0"), HasSubstr("box size")));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><collision><geometry><sphere radius="-1"/></geometry></collision></link>)")).what(),
              HasSubstr("sphere radius"));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><inertial><mass value="1e12"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)")).what(),
              AllOf(HasSubstr("link 'base' inertial"), HasSubstr("mass")));
}

TEST_F(BadInput, PathsEscapingThePackageRoots) {
  std::filesystem::create_directories(dir_.parent_path().parent_path() / "outside");
  test::write_file(dir_.parent_path().parent_path() / "outside", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="../../outside/m.obj"/></geometry></visual></link>)")).what(),
              HasSubstr("escapes its package root"));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="package://testpkg/../../outside/m.obj"/></geometry></visual></link>)")).what(),
              HasSubstr("escapes its package root"));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="/etc/hostname"/></geometry></visual></link>)")).what(),
              HasSubstr("absolute path"));
  EXPECT_THAT(urdf_error(robot_xml(R"(<link name="base"><visual><geometry><mesh filename="package://nopkg/m.obj"/></geometry></visual></link>)")).what(),
              AllOf(HasSubstr("package 'nopkg' not found"), HasSubstr("--package-path")));
}

TEST_F(BadInput, EmptyFiles) {
  EXPECT_THAT(world_error("").what(), AllOf(HasSubstr("w.yaml"), HasSubstr("empty")));
  EXPECT_THAT(urdf_error("  \n").what(), AllOf(HasSubstr("r.urdf"), HasSubstr("empty")));
}

TEST_F(BadInput, BinaryFiles) {
  EXPECT_THAT(world_error(std::string("name: w\0\x01\x02", 10)).what(), HasSubstr("binary"));
  EXPECT_THAT(urdf_error(std::string("\x7f" "ELF\0\0\0", 7)).what(), HasSubstr("binary"));
}

TEST_F(BadInput, AWorldWithNothingInIt) {
  EXPECT_THAT(world_error("name: w\n").what(), HasSubstr("the world is empty"));
  EXPECT_THAT(world_error("- just\n- a list\n").what(), HasSubstr("mapping at the top level"));
}

TEST_F(BadInput, UnsupportedJointTypeAndUnknownMaterial) {
  EXPECT_THAT(urdf_error(robot_xml(std::string(kGoodLink) + "<link name=\"b\"/><joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"b\"/></joint>")).what(),
              AllOf(HasSubstr("joint 'free'"), HasSubstr("unsupported joint type")));
  EXPECT_THAT(world_error("name: w\nfloor: {size: [2, 2], material: unobtainium}\n").what(),
              AllOf(HasSubstr("floor.material"), HasSubstr("unobtainium")));
}

TEST_F(BadInput, AMovingFurniturePartWithoutMass) {
  file("door.urdf", robot_xml("<link name=\"frame\"/><link name=\"door\"><collision><geometry><box size=\"0.8 0.04 2\"/></geometry></collision></link>"
                              "<joint name=\"hinge\" type=\"revolute\"><parent link=\"frame\"/><child link=\"door\"/><axis xyz=\"0 0 1\"/>"
                              "<limit lower=\"0\" upper=\"1.5\" effort=\"10\" velocity=\"1\"/></joint>"));
  const WorldModel w = load_world(file("w.yaml", "name: w\nmodels:\n  - {name: door, urdf: door.urdf}\n"), resolver_);
  const config::LoadError e = expect_load_error([&] { World world(w, nullptr, {}); });
  EXPECT_THAT(e.what(), AllOf(HasSubstr("door.urdf"), HasSubstr("link 'door'"), HasSubstr("mass > 0")));
}

TEST_F(BadInput, ScenarioFieldsAreChecked) {
  const auto world = file("w.yaml", "name: w\nfloor: {size: [2, 2]}\n");
  (void)world;
  const auto scenario = [&](const std::string& text) {
    const auto path = file("s.yaml", text);
    return expect_load_error([&] { load_scenario(path, resolver_); });
  };
  EXPECT_THAT(scenario("name: s\nworld: w.yaml\nseed: 1\n").what(), AllOf(HasSubstr("duration"), HasSubstr("required field is missing")));
  EXPECT_THAT(scenario("name: s\nworld: w.yaml\nseed: -3\nduration: 1\n").what(), AllOf(HasSubstr("seed"), HasSubstr("integer")));
  EXPECT_THAT(scenario("name: s\nworld: w.yaml\nseed: 1\nduration: 1\nevents: [{at: 5, command: {linear: 1}}]\n").what(),
              AllOf(HasSubstr("events[0].at"), HasSubstr("within the scenario's duration")));
  EXPECT_THAT(scenario("name: s\nworld: w.yaml\nseed: 1\nduration: 1\nevents: [{at: 0.5, set_joint: {model: cab, joint: j, position: 1}}]\n").what(),
              AllOf(HasSubstr("events[0].set_joint.model"), HasSubstr("name of a model")));
  EXPECT_THAT(scenario("name: s\nworld: w.yaml\nseed: 1\nduration: 1\nspeed: fast\n").what(), AllOf(HasSubstr("speed"), HasSubstr("unknown field")));
}

// --set PATH=VALUE: any field, validated as the file's; an error about what
// the flag wrote names the flag (and the scenario), not a line of the file.
TEST_F(BadInput, OverridesSetAnyFieldAndTheirErrorsNameTheFlag) {
  (void)file("w.yaml", "name: w\nfloor: {size: [2, 2]}\n");
  const auto path = file("s.yaml", "name: s\nworld: w.yaml\nseed: 1\nduration: 1\nevents: [{at: 0.5, command: {linear: 1}}]\n");
  const Scenario s = load_scenario(path, resolver_, {{"duration", "4", ""}, {"events[0].at", "3", ""}, {"seed", "7", ""}});
  EXPECT_EQ(s.duration_ns, drivers::seconds_to_ns(4.0));
  EXPECT_EQ(s.events.at(0).at_ns, drivers::seconds_to_ns(3.0));
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.overrides.size(), 3u);
  EXPECT_EQ(s.overrides[1].written, "events[0].at");

  const auto error = [&](const std::string& p, const std::string& v) {
    return expect_load_error([&] { load_scenario(path, resolver_, {{p, v, ""}}); });
  };
  const config::LoadError late = error("events[0].at", "5");
  EXPECT_THAT(late.what(), AllOf(HasSubstr("--set events[0].at=5: field 'events[0].at'"), HasSubstr("within the scenario's duration"),
                                 HasSubstr("(scenario " + path.string() + ")")));
  EXPECT_EQ(late.line(), 0);
  EXPECT_THAT(error("speed", "fast").what(), AllOf(HasSubstr("--set speed=fast"), HasSubstr("unknown field (expected one of:")));
  EXPECT_THAT(error("start.x", "abc").what(), AllOf(HasSubstr("--set start.x=abc"), HasSubstr("finite number")));
  EXPECT_THAT(error("events[3].at", "0.1").what(), HasSubstr("expected an index below 1"));
  // The file's own errors still name the file's line.
  const config::LoadError own = error("duration", "0.2");  // the file's event at 0.5 s is now late
  EXPECT_THAT(own.what(), HasSubstr("s.yaml:5: field 'events[0].at'"));
}

}  // namespace
}  // namespace sim
