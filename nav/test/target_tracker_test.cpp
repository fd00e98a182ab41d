#include "nav/target_tracker.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "nav/viewpoint.h"

namespace nav {
namespace {

using drivers::Pose2D;

perception::DetectedObject tracked_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  perception::DetectedObject o;
  o.min = min;
  o.max = max;
  o.centroid = 0.5 * (min + max);
  o.closest_distance_m = std::hypot(min.x(), 0.5 * (min.y() + max.y()));
  o.points = 100;
  return o;
}

drivers::TimeNs at_s(double s) { return drivers::seconds_to_ns(s); }

TEST(TargetTracker, ADetectionSeenThriceIsOneConfirmedTrackInOdom) {
  TargetTracker tracker;
  const Pose2D pose{1.0, 2.0, std::numbers::pi / 2};  // robot x is odom +y
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(tracker.tracks().empty() || !tracker.tracks()[0].confirmed);
    tracker.update({tracked_box({1.4, -0.1, 0.0}, {1.6, 0.1, 0.5})}, pose, at_s(0.2 * i));
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  const TrackExtent odom_axes = track_extent(tracker.tracks()[0], Pose2D{}, tracker.config());
  EXPECT_NEAR(odom_axes.centre().x(), 1.0, 1e-9);
  EXPECT_NEAR(odom_axes.centre().y(), 3.5, 1e-9);
  EXPECT_NEAR(track_distance(tracker.tracks()[0], {1.0, 2.0}), 1.4, 1e-9);
}

TEST(TargetTracker, ObjectsApartAreApartAndEachTrackTakesOneDetectionPerCycle) {
  TargetTracker tracker;
  const auto a = tracked_box({1.4, -0.1, 0.0}, {1.6, 0.1, 0.5});
  const auto b = tracked_box({1.4, 0.15, 0.0}, {1.6, 0.35, 0.5});  // 5 cm beside a: within association distance
  const auto c = tracked_box({3.0, -0.1, 0.0}, {3.2, 0.1, 0.5});
  tracker.update({a, b, c}, Pose2D{}, 0);
  tracker.update({a, b, c}, Pose2D{}, at_s(0.2));
  ASSERT_EQ(tracker.tracks().size(), 3u);
  for (const Track& t : tracker.tracks()) EXPECT_EQ(t.detections, 2);
}

TEST(TargetTracker, OneStrayObservationDoesNotGrowTheEstimate) {
  TargetTracker tracker;
  for (int i = 0; i < 5; ++i) tracker.update({tracked_box({1.4, -0.2, 0.0}, {1.8, 0.2, 0.5})}, Pose2D{}, at_s(0.2 * i));
  tracker.update({tracked_box({1.4, -0.2, 0.0}, {2.1, 0.2, 0.5})}, Pose2D{}, at_s(1.2));  // one noisy cycle
  EXPECT_NEAR(track_extent(tracker.tracks()[0], Pose2D{}, tracker.config()).max.x(), 1.8, 1e-9);
  tracker.update({tracked_box({1.4, -0.2, 0.0}, {2.1, 0.2, 0.5})}, Pose2D{}, at_s(1.4));  // seen again: real
  EXPECT_NEAR(track_extent(tracker.tracks()[0], Pose2D{}, tracker.config()).max.x(), 2.1, 1e-9);
}

TEST(TargetTracker, AFaceOnlyObjectGetsItsWidthAsDepthUntilASideIsSeen) {
  TargetTracker tracker;
  auto face = tracked_box({1.5, -0.25, 0.0}, {1.52, 0.25, 0.6});
  face.depth_is_lower_bound = true;
  for (int i = 0; i < 3; ++i) tracker.update({face}, Pose2D{}, at_s(0.2 * i));
  TrackExtent e = track_extent(tracker.tracks()[0], Pose2D{}, tracker.config());
  EXPECT_TRUE(e.depth_assumed);
  EXPECT_NEAR(e.max.x() - e.min.x(), 0.5, 1e-9);
  // From the side (the robot moved to (1.6, -1.2), looking at +y), the
  // object's depth along the first frame's x is 0.3 m.
  const Pose2D side{1.6, -1.2, std::numbers::pi / 2};
  auto seen = tracked_box({0.95, -0.15, 0.0}, {1.45, 0.15, 0.6});  // in the side pose's frame
  seen.depth_is_lower_bound = true;
  for (int i = 0; i < 2; ++i) tracker.update({seen}, side, at_s(1.0 + 0.2 * i));
  e = track_extent(tracker.tracks()[0], Pose2D{}, tracker.config());
  EXPECT_FALSE(e.depth_assumed);
  EXPECT_NEAR(e.max.x(), 1.75, 1e-9);
}

TEST(TargetTracker, FarSideFromDepthViewsKeepsTheOneSideViewTheTrimWouldDrop) {
  // A 0.3 m box seen nine times from the front (its front face only, the
  // depth a lower bound) and once from the side, where its back shows.
  for (const bool from_depth_views : {false, true}) {
    TrackerConfig config;
    config.far_side_from_depth_views = from_depth_views;
    TargetTracker tracker(config);
    auto face = tracked_box({3.0, -0.15, 0.0}, {3.03, 0.15, 0.45});
    face.depth_is_lower_bound = true;
    for (int i = 0; i < 9; ++i) tracker.update({face}, Pose2D{}, at_s(0.2 * i));
    const Pose2D side{3.15, -1.5, std::numbers::pi / 2};  // looking at +y, the box 1.5 m ahead
    auto seen = tracked_box({1.35, -0.15, 0.0}, {1.65, 0.15, 0.45});
    seen.depth_is_lower_bound = true;
    tracker.update({seen}, side, at_s(2.0));
    const TrackExtent e = track_extent(tracker.tracks()[0], Pose2D{}, tracker.config());
    EXPECT_FALSE(e.depth_assumed);
    // All ten vote: the trim drops the one that saw the back.
    EXPECT_NEAR(e.max.x(), from_depth_views ? 3.3 : 3.03, 1e-9) << from_depth_views;
  }
}

// A 0.8 x 0.4 m footprint turned by `yaw` about `centre` (base_link), as
// the detector's outline holds it: its corners are its extreme points.
perception::DetectedObject turned_box(const Eigen::Vector2d& centre, double yaw) {
  perception::DetectedObject o;
  const Eigen::Rotation2Dd r(yaw);
  Eigen::Vector2d lo = centre, hi = centre;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-0.2, -0.4), Eigen::Vector2d(0.2, -0.4), Eigen::Vector2d(0.2, 0.4),
                                   Eigen::Vector2d(-0.2, 0.4)}) {
    o.outline.push_back(centre + r * c);
    lo = lo.cwiseMin(o.outline.back());
    hi = hi.cwiseMax(o.outline.back());
  }
  o.min = {lo.x(), lo.y(), 0.0};
  o.max = {hi.x(), hi.y(), 0.9};
  o.centroid = 0.5 * (o.min + o.max);
  o.closest_distance_m = lo.x();
  o.points = 100;
  return o;
}

TEST(TargetTracker, ViewsFromAnotherHeadingDoNotInflateTheEstimate) {
  // The same cabinet seen from the start (aligned) and from a pose turned by
  // 45 deg: in the start's axes the union stays 0.4 x 0.8 m. Through the
  // turned view's box (no outline) it grows to 0.85 x 0.85 m.
  const Pose2D start{}, turned{1.0, -1.0, std::numbers::pi / 4};
  const Eigen::Vector2d centre_odom(2.5, 0.0);
  const Eigen::Vector2d in_turned = drivers::apply_inverse(turned, centre_odom);
  for (const bool with_outline : {true, false}) {
    TrackerConfig config;
    config.merge_outlines = true;
    TargetTracker tracker(config);
    perception::DetectedObject a = turned_box({2.5, 0.0}, 0.0), b = turned_box(in_turned, -std::numbers::pi / 4);
    if (!with_outline) a.outline.clear(), b.outline.clear();
    for (int i = 0; i < 4; ++i) tracker.update({a}, start, at_s(0.2 * i));
    for (int i = 4; i < 12; ++i) tracker.update({b}, turned, at_s(0.2 * i));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    const TrackExtent e = track_extent(tracker.tracks()[0], start, tracker.config());
    if (with_outline) {
      EXPECT_NEAR(e.max.x() - e.min.x(), 0.4, 1e-6);
      EXPECT_NEAR(e.max.y() - e.min.y(), 0.8, 1e-6);
    } else {
      EXPECT_GT(e.max.x() - e.min.x(), 0.8);
    }
  }
}

TEST(TargetTracker, AFullTrackKeepsItsOldestViewsThinnedNotDropped) {
  // Seen whole from the front, then, from the viewpoint beyond its back,
  // only a fragment of its back for longer than max_observations: the
  // front's views still set the estimate (keeping only the newest, the
  // estimate would be the fragment's, as with thin_when_full off).
  for (const bool thin : {true, false}) {
  TrackerConfig config;
  config.thin_when_full = thin;
  TargetTracker tracker(config);
  const auto whole = tracked_box({1.4, -0.2, 0.0}, {1.8, 0.2, 0.5});
  const auto fragment = tracked_box({0.7, -0.05, 0.0}, {0.8, 0.05, 0.5});  // odom x 1.7 .. 1.8
  const Pose2D behind{2.5, 0.0, std::numbers::pi};
  for (int i = 0; i < 20; ++i) tracker.update({whole}, Pose2D{}, at_s(0.2 * i));
  for (int i = 20; i < 400; ++i) tracker.update({fragment}, behind, at_s(0.2 * i));
  const Track& t = tracker.tracks()[0];
  EXPECT_LE(static_cast<int>(t.observations.size()), tracker.config().max_observations);
  const TrackExtent e = track_extent(t, Pose2D{}, tracker.config());
  EXPECT_NEAR(e.max.y() - e.min.y(), thin ? 0.4 : 0.1, 1e-9);
  }
}

TEST(TargetTracker, ByMajorityOneUncutOrGroundedDetectionDoesNotMakeACornerATarget) {
  // A table's corner, cut by the view's side and crossed by the laser only
  // at a leg, five times; once, a leg's detection joins its track.
  auto corner = tracked_box({1.8, -0.3, 0.0}, {2.5, -0.17, 0.5});
  corner.cut_side = true;
  corner.laser_coverage = 0.25;
  auto leg = tracked_box({2.4, -0.25, 0.0}, {2.5, -0.2, 0.43});
  leg.laser_coverage = 1.0;
  for (const bool majority : {true, false}) {
    TrackerConfig config;
    config.by_majority = majority;
    config.min_laser_coverage = 0.5;
    TargetTracker tracker(config);
    for (int i = 0; i < 6; ++i) tracker.update({i == 2 ? leg : corner}, Pose2D{}, at_s(0.2 * i));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks()[0].seen_whole, !majority);
    EXPECT_EQ(tracker.tracks()[0].grounded, !majority);
  }
  // A box seen whole and crossed by the laser in most detections stays one.
  TrackerConfig config;
  config.by_majority = true;
  config.min_laser_coverage = 0.5;
  TargetTracker tracker(config);
  auto box = tracked_box({1.8, -0.15, 0.0}, {2.1, 0.15, 0.45});
  box.laser_coverage = 0.9;
  auto cut = box;
  cut.cut_side = true;
  for (int i = 0; i < 6; ++i) tracker.update({i == 2 ? cut : box}, Pose2D{}, at_s(0.2 * i));
  EXPECT_TRUE(tracker.tracks()[0].seen_whole);
  EXPECT_TRUE(tracker.tracks()[0].grounded);
}

TEST(TargetTracker, UnconfirmedTracksAreForgottenConfirmedOnesKept) {
  TargetTracker tracker;
  const auto noise = tracked_box({2.0, 1.0, 0.0}, {2.05, 1.05, 0.2});
  const auto real = tracked_box({1.4, -0.1, 0.0}, {1.6, 0.1, 0.5});
  tracker.update({noise, real}, Pose2D{}, 0);
  tracker.update({real}, Pose2D{}, at_s(0.2));
  tracker.update({real}, Pose2D{}, at_s(0.4));
  tracker.update({}, Pose2D{}, at_s(10.0));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
}

TEST(TargetTracker, TheTargetIsTheNearestQualifyingTrackOverAllThatWasSeen) {
  TargetTracker tracker;
  const ViewpointConfig config;
  auto near = tracked_box({1.2, -0.2, 0.0}, {1.6, 0.2, 0.6});
  auto far = tracked_box({2.5, -0.2, 0.0}, {2.9, 0.2, 0.6});
  auto laser = tracked_box({0.8, 1.0, 0.0}, {1.0, 1.2, 0.36});
  laser.laser_only = true;
  auto corner = tracked_box({1.0, -1.5, 0.6}, {1.3, -1.2, 0.75});  // a table top's corner, cut by the view
  corner.cut_side = true;
  auto big = tracked_box({0.9, 1.6, 0.0}, {2.3, 2.9, 0.7});
  for (int i = 0; i < 3; ++i) tracker.update({near, far, laser, corner, big}, Pose2D{}, at_s(0.2 * i));
  // Turned away: only the far box in view; the near one is still the target.
  for (int i = 0; i < 3; ++i) tracker.update({far}, Pose2D{}, at_s(1.0 + 0.2 * i));
  const auto chosen = choose_target_track(tracker, Pose2D{}, config);
  ASSERT_TRUE(chosen.has_value());
  const TrackExtent e = track_extent(*tracker.find(*chosen), Pose2D{}, tracker.config());
  EXPECT_NEAR(e.min.x(), 1.2, 1e-9);
  // Without the near box, neither the laser-only track, the corner cut by
  // the view nor the big one qualifies: the far box does.
  TargetTracker others;
  for (int i = 0; i < 3; ++i) others.update({far, laser, corner, big}, Pose2D{}, at_s(0.2 * i));
  const auto other = choose_target_track(others, Pose2D{}, config);
  ASSERT_TRUE(other.has_value());
  EXPECT_NEAR(track_extent(*others.find(*other), Pose2D{}, others.config()).min.x(), 2.5, 1e-9);
  // Cut by the view's side but standing on the floor (Figure 5's box, whose
  // bar leaves the view), it qualifies.
  TargetTracker standing;
  auto cut_box = tracked_box({1.4, -0.3, 0.0}, {1.7, 0.1, 0.5});
  cut_box.cut_side = true;
  for (int i = 0; i < 3; ++i) standing.update({cut_box, corner}, Pose2D{}, at_s(0.2 * i));
  const auto cut = choose_target_track(standing, Pose2D{}, config);
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(track_extent(*standing.find(*cut), Pose2D{}, standing.config()).min.x(), 1.4, 1e-9);
}

TEST(TargetTracker, TheGoalIsSectionFivesFormulaInTheSelectionFrame) {
  TrackExtent e;
  e.min = {1.3, 0.0};
  e.max = {1.7, 0.4};
  const ViewpointConfig config;  // standoff 0.6
  const Pose2D frame{1.0, 2.0, std::numbers::pi / 2};
  const Pose2D goal = viewpoint_goal_from_extent(e, frame, config);
  // Local (1.5 + 0.4 + 0.6, 0.2) = (2.5, 0.2); robot x is odom +y.
  EXPECT_NEAR(goal.x_m, 1.0 - 0.2, 1e-9);
  EXPECT_NEAR(goal.y_m, 2.0 + 2.5, 1e-9);
  EXPECT_NEAR(goal.yaw_rad, std::atan2(frame.y_m - goal.y_m, frame.x_m - goal.x_m), 1e-9);
}

}  // namespace
}  // namespace nav
