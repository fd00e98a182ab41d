// The table of assertion kinds: every kind loads from YAML and is judged,
// and the messages that list the kinds list exactly the table's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "config/load_error.h"
#include "sim/assertion_kinds.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"
#include "lane_world.h"

namespace sim {
namespace {

using ::testing::HasSubstr;

// One valid entry per kind; a kind added to the table without one here fails EveryKindLoadsAndIsJudged.
const std::map<std::string, std::string>& samples() {
  static const std::map<std::string, std::string> s = {
      {"no_contact", "{with: [box]}"},
      {"touches", "{any_of: box}"},
      {"min_clearance", "{to: box, distance: 0.1}"},
      {"never_falls", "{}"},
      {"stops_before_edge", "{from: [1.35, -1], to: [1.35, 1], min: 0.05, max: 0.5}"},
      {"passes_under", "{body: box}"},
      {"reaches_goal", "{x: 1, y: 0, within: 0.3}"},
      {"detects", "{body: can, by: 0.3}"},
      {"obstacle_at", "{x: 1.35, y: 0, by: 0.3}"},
      {"visible", "{body: box, camera: chase, at: 0.2}"},
      {"not_visible", "{body: can, camera: top}"},
      {"final_pose_in", "{min: [0, -1], max: [2, 1]}"},
      {"never_enters", "{min: [2, -1], max: [3, 1]}"},
      {"moved", "{body: can}"},
      {"progress", "{min_distance: 0.05}"},
      {"never_crosses", "{from: [1.35, -1], to: [1.6, 1]}"},
      {"stack_status", "{is: blocked}"},
      {"reaches", "{min: [0, -1], max: [2, 1]}"},
      {"ends_at", "{x: 0, y: 0, yaw: 0}"},
      {"ends_at_viewpoint", "{body: box}"},
      {"targets", "{body: box, by: 0.3}"},
      {"matches_golden", "{camera: top, golden: g.png, at: 0.2}"},
  };
  return s;
}

class AssertionKinds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("assertion_kinds");
    test::write_file(dir_, "w.yaml", kLaneWorld);
  }
  std::filesystem::path write(const std::string& assertions) {
    return test::write_file(dir_, "s.yaml",
                            "name: lane\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: 0.3\n"
                            "task: {velocity: {linear: 0.3}}\nassertions:\n" + assertions);
  }
  std::string error(const std::string& assertions) {
    SCOPED_TRACE(assertions);
    return test::expect_load_error([&] { load_scenario(write(assertions), test::repo_resolver()); }).what();
  }
  std::filesystem::path dir_;
};

TEST_F(AssertionKinds, TheTableListsEachKindOnceInTheMessagesOrder) {
  std::vector<std::string> names;
  for (const auto& k : assertion_kinds()) names.emplace_back(k.name);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // The CLI's tests and the scenario summaries hold this list.
  EXPECT_EQ(assertion_kind_names(),
            "no_contact, touches, min_clearance, never_falls, stops_before_edge, passes_under, reaches_goal, detects, "
            "obstacle_at, visible, not_visible, final_pose_in, never_enters, moved, progress, never_crosses, stack_status, reaches, "
            "ends_at, ends_at_viewpoint, targets, matches_golden");
  for (const auto& k : assertion_kinds()) {
    EXPECT_EQ(find_assertion_kind(k.name), &k);
    EXPECT_NE(k.load, nullptr);
    EXPECT_NE(k.make_judge, nullptr);
  }
  EXPECT_EQ(find_assertion_kind("no_such_check"), nullptr);
}

TEST_F(AssertionKinds, TheUnknownKindMessageListsExactlyTheTablesKinds) {
  EXPECT_THAT(error("  - no_such_check: {}\n"), HasSubstr("a known assertion (" + assertion_kind_names() + "), got 'no_such_check'"));
  EXPECT_THAT(error("  - {no_contact: {}, never_falls: {}}\n"), HasSubstr("one assertion: a mapping with one key (" + assertion_kind_names() + ")"));
}

TEST_F(AssertionKinds, ObstacleAtTakesAPlaceOrABodyAndAWindow) {
  EXPECT_THAT(error("  - obstacle_at: {x: 1, y: 0, body: box}\n"), HasSubstr("either x and y (a place) or body (a body wherever it is)"));
  EXPECT_THAT(error("  - obstacle_at: {tolerance: 0.2}\n"), HasSubstr("either x and y (a place) or body"));
  EXPECT_THAT(error("  - obstacle_at: {body: no_such_body}\n"), HasSubstr("no_such_body"));
  EXPECT_THAT(error("  - obstacle_at: {body: box, after: 0.2, by: 0.1}\n"), HasSubstr("'assertions[0].obstacle_at.after': expected a time before 'by'"));
  const Scenario s = load_scenario(write("  - obstacle_at: {body: box, after: 0.1, by: 0.2}\n"), test::repo_resolver());
  const auto& o = std::any_cast<const ObstacleAt&>(s.assertions.at(0).check);
  EXPECT_EQ(o.body, "box");
  EXPECT_EQ(o.after_ns, 100'000'000);
}

TEST_F(AssertionKinds, APictureMayNameTheRobotByItsRobotYamlName) {
  const Scenario s = load_scenario(write("  - not_visible: {body: pioneer3dx, camera: top, at: 0.1}\n"), test::repo_resolver());
  EXPECT_EQ(std::any_cast<const Visible&>(s.assertions.at(0).check).body, "pioneer3dx");
  EXPECT_THAT(error("  - visible: {body: pioneer, camera: top}\n"), HasSubstr("pioneer3dx), got 'pioneer'"));
}

// A picture at a time, at the robot's first rest, at some moment of a window or throughout one (issue 16).
TEST_F(AssertionKinds, APictureIsJudgedAtATimeARestOrOverAWindow) {
  const Scenario s = load_scenario(write("  - visible: {body: box, camera: chase, at: rest}\n"
                                         "  - visible: {body: box, camera: chase, within: [0.1, 0.2]}\n"
                                         "  - not_visible: {body: can, camera: top, during: [0, 0.3], every: 0.1}\n"
                                         "  - not_visible: {body: can, camera: top}\n"),
                                   test::repo_resolver());
  const auto& rest = std::any_cast<const Visible&>(s.assertions.at(0).check);
  EXPECT_EQ(rest.when, Visible::When::kRest);
  const auto& within = std::any_cast<const Visible&>(s.assertions.at(1).check);
  EXPECT_EQ(within.when, Visible::When::kWithin);
  EXPECT_EQ(within.from_ns, 100'000'000);
  EXPECT_EQ(within.until_ns, 200'000'000);
  EXPECT_EQ(within.every_ns, 250'000'000);
  const auto& during = std::any_cast<const Visible&>(s.assertions.at(2).check);
  EXPECT_EQ(during.when, Visible::When::kDuring);
  EXPECT_EQ(during.every_ns, 100'000'000);
  const auto& end = std::any_cast<const Visible&>(s.assertions.at(3).check);
  EXPECT_EQ(end.when, Visible::When::kAt);
  EXPECT_EQ(end.at_ns, s.duration_ns);
}

TEST_F(AssertionKinds, APictureWindowIsCheckedLikeTheFile) {
  EXPECT_THAT(error("  - visible: {body: box, camera: chase, at: 0.1, within: [0, 0.2]}\n"), HasSubstr("expected one of at, within and during"));
  EXPECT_THAT(error("  - visible: {body: box, camera: chase, within: [0.1]}\n"), HasSubstr("within': expected [from, until]: two times in s"));
  EXPECT_THAT(error("  - visible: {body: box, camera: chase, within: [0.3, 0.1]}\n"), HasSubstr("within[1]': expected a time not before from"));
  EXPECT_THAT(error("  - visible: {body: box, camera: chase, every: 0.1}\n"), HasSubstr("every': expected no every without within or during"));
  EXPECT_THAT(error("  - visible: {body: box, camera: chase, at: soon}\n"), HasSubstr("at': expected"));
}

// Each kind alone, loaded and run: its judge decides by the end (nothing is left undecided).
TEST_F(AssertionKinds, EveryKindLoadsAndIsJudged) {
  for (const auto& k : assertion_kinds()) {
    const std::string name(k.name);
    SCOPED_TRACE(name);
    ASSERT_EQ(samples().count(name), 1u) << "add a sample for the new kind";
    const Scenario s = load_scenario(write("  - " + name + ": " + samples().at(name) + "\n"), test::repo_resolver());
    ASSERT_EQ(s.assertions.size(), 1u);
    EXPECT_EQ(s.assertions[0].kind, name);
    EXPECT_EQ(s.assertions[0].line, 8);
    const RunResult r = run_scenario(s);
    ASSERT_EQ(r.assertions.size(), 1u);
    EXPECT_EQ(r.assertions[0].kind, name);
    EXPECT_FALSE(r.assertions[0].message.empty());
    EXPECT_THAT(r.assertions[0].message, ::testing::Not(HasSubstr("undecided")));
  }
}

}  // namespace
}  // namespace sim
