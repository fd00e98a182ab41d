#include "nav/reactive_config.h"

#include <gtest/gtest.h>

#include <string>

#include "config/load_error.h"

namespace nav {
namespace {

ReactiveConfig load(const std::string& text) {
  return load_reactive_config(config::YamlNode::from_text(text, "test.yaml", "reactive"));
}

// The error message loading `text` must throw.
std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const config::LoadError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}

TEST(ReactiveConfigLoad, ReadsTheNewFields) {
  const ReactiveConfig c = load("{a_max: 0.5, min_speed: 0.08, back: 0.25, footprint_half_width: 0.2, turn_sweep_deg: 20, max_backoffs: 3}");
  EXPECT_DOUBLE_EQ(c.a_max_mps2, 0.5);
  EXPECT_DOUBLE_EQ(c.min_speed_mps, 0.08);
  EXPECT_DOUBLE_EQ(c.back_m, 0.25);
  EXPECT_DOUBLE_EQ(c.footprint_half_width_m, 0.2);
  EXPECT_NEAR(c.turn_sweep_rad, 20 * 3.14159265358979 / 180, 1e-9);
  EXPECT_EQ(c.max_backoffs, 3);
  EXPECT_DOUBLE_EQ(load("{}").a_max_mps2, 1.0);  // the Pioneer's max_linear_accel
}

TEST(ReactiveConfigLoad, BadValuesNameTheFieldAndWhatWasExpected) {
  EXPECT_NE(error_of("{a_max: -1}").find("a_max"), std::string::npos);
  EXPECT_NE(error_of("{max_backoffs: 1.5}").find("max_backoffs"), std::string::npos);
  EXPECT_NE(error_of("{min_speed: 0.01}").find("stopped_speed below min_speed"), std::string::npos);
  EXPECT_NE(error_of("{dto_max: 0.2}").find("dto_min below dto_max"), std::string::npos);
  EXPECT_NE(error_of("{brake: 1}").find("brake"), std::string::npos);
  EXPECT_NE(error_of("{a_max: -1}").find("test.yaml"), std::string::npos);
}

}  // namespace
}  // namespace nav
