// junit.xml's structure: one suite per scenario, one case per assertion,
// failures counted and their messages escaped.
#include "apps/junit_report.h"

#include <gtest/gtest.h>

namespace apps {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

sim::Scenario named_scenario(const std::string& name) {
  sim::Scenario s;
  s.name = name;
  return s;
}

RunRecord run_with(std::vector<sim::AssertionResult> assertions) {
  RunRecord r;
  r.wall_s = 1.5;
  r.result.assertions = std::move(assertions);
  for (const auto& a : r.result.assertions) r.result.passed = r.result.passed && a.passed;
  return r;
}

TEST(JunitXml, OneCasePerAssertionAndTheFailuresCounted) {
  const RunRecord run = run_with({{"no_contact", 10, true, "held", -1, "", {}}, {"reaches_goal", 11, false, "not reached", 5, "", {}}});
  const std::string xml = junit_xml(named_scenario("cans"), {run}, false);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"2\" failures=\"1\" time=\"1.5\">\n", 0), 0u) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"scenario.cans\" tests=\"2\" failures=\"1\" errors=\"0\" time=\"1.5\">"), std::string::npos) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 2);
  EXPECT_NE(xml.find("<testcase classname=\"scenario.cans\" name=\"no_contact (line 10)\" time=\"0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"scenario.cans\" name=\"reaches_goal (line 11)\" time=\"0\">\n"
                     "      <failure message=\"not reached\">not reached</failure>\n    </testcase>"),
            std::string::npos)
      << xml;
  EXPECT_EQ(count(xml, "<failure "), 1);
  EXPECT_TRUE(xml.ends_with("  </testsuite>\n</testsuites>\n"));
}

// The robot falling out of the world is the run's own check, not a line of the file.
TEST(JunitXml, AResultWithNoLineIsNamedByItsKindAlone) {
  const RunRecord run = run_with({{"stays_in_world", 0, false, "the robot fell out of the world at t = 3.620 s", 3, "", {}}});
  const std::string xml = junit_xml(named_scenario("edge"), {run}, false);
  EXPECT_NE(xml.find("name=\"stays_in_world\" time=\"0\">\n      <failure message=\"the robot fell out of the world at t = 3.620 s\">"),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("line 0"), std::string::npos) << xml;
}

TEST(JunitXml, MessagesAndNamesAreEscaped) {
  const RunRecord run = run_with({{"no_contact", 3, false, "x < 0.2 & \"can_1\" 'hit'", 5, "", {}}});
  const std::string xml = junit_xml(named_scenario("a<b&\"c\""), {run}, false);
  EXPECT_NE(xml.find("name=\"scenario.a&lt;b&amp;&quot;c&quot;\""), std::string::npos) << xml;
  const std::string escaped = "x &lt; 0.2 &amp; &quot;can_1&quot; &apos;hit&apos;";
  EXPECT_NE(xml.find("<failure message=\"" + escaped + "\">" + escaped + "</failure>"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("\"can_1\""), std::string::npos);
}

TEST(JunitXml, ARunWithoutAssertionsIsOneCaseTimedByTheRun) {
  RunRecord run;
  run.wall_s = 2.5;
  const std::string xml = junit_xml(named_scenario("demo"), {run}, true);
  EXPECT_EQ(count(xml, "<testcase "), 1);
  EXPECT_NE(xml.find("name=\"run\" time=\"2.5\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("failures=\"0\""), std::string::npos);
}

TEST(JunitXml, ADivergingBodyFailsAPhysicsCase) {
  RunRecord run = run_with({{"no_contact", 3, true, "held", -1, "", {}}});
  run.result.passed = false;
  run.result.failures = {"physics diverged: body 'can_1' has a non-finite state at t=1.000000 s"};
  const std::string xml = junit_xml(named_scenario("demo"), {run}, false);
  EXPECT_EQ(count(xml, "<testcase "), 2);
  EXPECT_NE(xml.find("name=\"physics\" time=\"0\">\n      <failure message=\"physics diverged: body &apos;can_1&apos;"), std::string::npos) << xml;
}

TEST(JunitXml, TrialsNameTheirSeedAndAddTheSuccessRate) {
  sim::Scenario s = named_scenario("fig5");
  s.trials = sim::Trials{{4, 9}, 1.0};
  RunRecord a = run_with({{"reaches_goal", 8, true, "reached", 5, "", {}}});
  a.result.seed = 4;
  RunRecord b = run_with({{"reaches_goal", 8, false, "not reached", 5, "", {}}});
  b.result.seed = 9;
  const std::string xml = junit_xml(s, {a, b}, false);
  EXPECT_EQ(count(xml, "<testcase "), 3);
  EXPECT_NE(xml.find("name=\"seed 4: reaches_goal (line 8)\" time=\"0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"seed 9: reaches_goal (line 8)\" time=\"0\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"success rate\" time=\"0\">\n      <failure message=\"below min_success_rate\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuites tests=\"3\" failures=\"2\" time=\"3\">"), std::string::npos) << xml;
}

}  // namespace
}  // namespace apps
