#include "drivers/sim_time.h"

#include <gtest/gtest.h>

namespace drivers {
namespace {

TEST(SimTime, LaserPeriodIsExactInNanoseconds) {
  EXPECT_EQ(seconds_to_ns(0.01332), 13'320'000);
  EXPECT_EQ(seconds_to_ns(0.001), kNsPerMillisecond);
  EXPECT_EQ(seconds_to_ns(-2.5), -2'500'000'000);
}

TEST(SimTime, RejectsTimesOutsideTheRange) {
  EXPECT_THROW(seconds_to_ns(1e12), std::out_of_range);
  EXPECT_THROW(seconds_to_ns(std::numeric_limits<double>::quiet_NaN()), std::out_of_range);
}

TEST(SimTime, RoundTripsSeconds) { EXPECT_DOUBLE_EQ(ns_to_seconds(seconds_to_ns(3.25)), 3.25); }

}  // namespace
}  // namespace drivers
