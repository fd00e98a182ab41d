#include "apps/junit_report.h"

#include <sstream>

#include "apps/output_files.h"

namespace apps {

std::string junit_xml(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, bool passed) {
  struct Case {
    std::string name;
    double time_s;
    std::string failure;  // empty: passed
  };
  std::vector<Case> cases;
  double total_s = 0.0;
  for (const auto& run : runs) {
    total_s += run.wall_s;
    const std::string prefix = scenario.trials ? "seed " + std::to_string(run.result.seed) + ": " : "";
    for (const auto& a : run.result.assertions) {
      // Results with no line are not the file's assertions (stays_in_world: the run's own check).
      const std::string line = a.line > 0 ? " (line " + std::to_string(a.line) + ")" : "";
      cases.push_back({prefix + a.kind + line, 0.0, a.passed ? "" : a.message});
    }
    // Failures that are not assertions (a diverging body) still fail a case.
    for (const auto& f : run.result.failures) {
      if (f.rfind("physics diverged", 0) == 0) cases.push_back({prefix + "physics", 0.0, f});
    }
    if (run.result.assertions.empty()) cases.push_back({prefix + "run", run.wall_s, run.result.passed ? "" : "failed"});
  }
  if (scenario.trials) cases.push_back({"success rate", 0.0, passed ? "" : "below min_success_rate"});
  int failures = 0;
  for (const auto& c : cases) failures += c.failure.empty() ? 0 : 1;
  std::ostringstream out;
  const std::string suite = xml_escape(scenario.name);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites tests=\"" << cases.size() << "\" failures=\"" << failures << "\" time=\"" << total_s << "\">\n";
  out << "  <testsuite name=\"scenario." << suite << "\" tests=\"" << cases.size() << "\" failures=\"" << failures
      << "\" errors=\"0\" time=\"" << total_s << "\">\n";
  for (const auto& c : cases) {
    out << "    <testcase classname=\"scenario." << suite << "\" name=\"" << xml_escape(c.name) << "\" time=\"" << c.time_s << "\"";
    if (c.failure.empty()) {
      out << "/>\n";
    } else {
      out << ">\n      <failure message=\"" << xml_escape(c.failure) << "\">" << xml_escape(c.failure) << "</failure>\n    </testcase>\n";
    }
  }
  out << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

}  // namespace apps
