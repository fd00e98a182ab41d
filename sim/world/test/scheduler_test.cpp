#include "sim/scheduler.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sim {
namespace {

TEST(Scheduler, LaserTicksStayOnExactMultiplesOf13_32msForAnHour) {
  Scheduler s;
  std::vector<drivers::TimeNs> ticks;
  s.add_periodic("laser", 13'320'000, 0, [&](const Tick& t) { ticks.push_back(t.now_ns); });
  s.run_until(3600 * drivers::kNsPerSecond);
  ASSERT_EQ(ticks.size(), 3600'000'000'000 / 13'320'000 + 1);
  for (std::size_t k = 0; k < ticks.size(); ++k) ASSERT_EQ(ticks[k], static_cast<drivers::TimeNs>(k) * 13'320'000);
}

TEST(Scheduler, RunsTicksInTimeOrderAndTiesInRegistrationOrder) {
  Scheduler s;
  std::vector<std::string> log;
  s.add_periodic("physics", 1'000'000, 1'000'000, [&](const Tick& t) { log.push_back("p" + std::to_string(t.now_ns / 1'000'000)); });
  s.add_periodic("sensor", 2'000'000, 0, [&](const Tick& t) { log.push_back("s" + std::to_string(t.now_ns / 1'000'000)); });
  s.add_once("event", 3'000'000, [&](const Tick&) { log.push_back("e3"); });
  s.run_until(4'000'000);
  const std::vector<std::string> expected{"s0", "p1", "p2", "s2", "p3", "e3", "p4", "s4"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(s.now_ns(), 4'000'000);
}

TEST(Scheduler, ContinuesWhereItStoppedAndAcceptsClientsAddedFromACallback) {
  Scheduler s;
  int late_calls = 0;
  std::vector<std::int64_t> indices;
  s.add_periodic("tick", 10, 0, [&](const Tick& t) {
    indices.push_back(t.index);
    if (t.index == 1) s.add_periodic("late", 10, t.now_ns + 5, [&](const Tick&) { ++late_calls; });
  });
  s.run_until(25);
  s.run_until(50);
  EXPECT_EQ(indices, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(late_calls, 4);  // at 15, 25, 35, 45
}

TEST(Scheduler, RejectsNonPositivePeriodsAndPastEvents) {
  Scheduler s;
  EXPECT_THROW(s.add_periodic("bad", 0, 0, [](const Tick&) {}), std::invalid_argument);
  s.run_until(100);
  EXPECT_THROW(s.add_once("past", 50, [](const Tick&) {}), std::invalid_argument);
}

}  // namespace
}  // namespace sim
