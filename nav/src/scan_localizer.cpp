#include "nav/scan_localizer.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace nav {

ScanLocalizerConfig load_scan_localizer_config(const config::YamlNode& node) {
  node.allow_only({"enabled", "max_range", "cell", "max_correspondence", "huber", "min_pairs", "max_iterations",
                   "min_information", "max_step", "max_step_yaw", "max_outline_points"});
  ScanLocalizerConfig c;
  c.enabled = node.boolean_or("enabled", c.enabled);
  c.max_range_m = node.number_or("max_range", c.max_range_m, 0.1, 100.0, "m");
  c.cell_m = node.number_or("cell", c.cell_m, 0.005, 1.0, "m");
  c.max_correspondence_m = node.number_or("max_correspondence", c.max_correspondence_m, 0.01, 2.0, "m");
  c.huber_m = node.number_or("huber", c.huber_m, 0.001, 1.0, "m");
  if (const auto n = node.optional("min_pairs")) c.min_pairs = static_cast<int>(n->integer(3, 100000));
  if (const auto n = node.optional("max_iterations")) c.max_iterations = static_cast<int>(n->integer(1, 100));
  c.min_information = node.number_or("min_information", c.min_information, 0.0, 1e6, "points");
  c.max_step_m = node.number_or("max_step", c.max_step_m, 0.0, 10.0, "m");
  c.max_step_rad = node.number_or("max_step_yaw", c.max_step_rad, 0.0, 3.2, "rad");
  if (const auto n = node.optional("max_outline_points")) c.max_outline_points = static_cast<std::size_t>(n->integer(0, 10'000'000));
  return c;
}

namespace {

// A point's neighbours in the scan (beams either side, on the same surface).
constexpr int kNormalBeams = 2;
constexpr double kNormalReachM = 0.15;
// Only a level scan draws the outline: a pitched one hits the floor.
constexpr double kLevelRad = 0.0175;
// Characteristic length turning yaw into metres, so that one threshold
// judges every direction of the step.
constexpr double kYawLengthM = 1.0;
// Normals within 30 degrees: the same surface.
constexpr double kSameSurfaceCos = 0.866;

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

ScanLocalizer::ScanLocalizer(const ScanLocalizerConfig& config, const perception::LaserMount& mount)
    : config_(config), mount_(mount) {}

drivers::Pose2D ScanLocalizer::corrected(const drivers::Pose2D& odom) const {
  drivers::Pose2D p = drivers::compose(correction_, odom);
  p.yaw_rad = drivers::wrap_angle(p.yaw_rad);
  return p;
}

std::int64_t ScanLocalizer::bucket_of(const Eigen::Vector2d& p) const {
  const auto bx = static_cast<std::int64_t>(std::floor(p.x() / config_.max_correspondence_m));
  const auto by = static_cast<std::int64_t>(std::floor(p.y() / config_.max_correspondence_m));
  return bx * 2'000'003 + by;
}

void ScanLocalizer::scan_points(const drivers::LaserScan& scan, std::vector<ScanPoint2>* out) {
  out->clear();
  perception::project_scan(scan, mount_, &directions_, &projected_);
  const auto n = static_cast<int>(projected_.size());
  const auto usable = [&](int i) {
    const perception::ScanPoint& s = projected_[static_cast<std::size_t>(i)];
    return !s.max_range && std::isfinite(s.range_m) && s.range_m > scan.range_min_m && s.range_m <= config_.max_range_m;
  };
  for (int i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    const Eigen::Vector2d p = projected_[static_cast<std::size_t>(i)].p.head<2>();
    // The surface's normal from the beams either side that hit it too.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    int count = 0;
    for (int j = std::max(0, i - kNormalBeams); j <= std::min(n - 1, i + kNormalBeams); ++j) {
      if (!usable(j)) continue;
      const Eigen::Vector2d q = projected_[static_cast<std::size_t>(j)].p.head<2>();
      if ((q - p).norm() > kNormalReachM) continue;
      mean += q;
      scatter += q * q.transpose();
      ++count;
    }
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    if (count >= 3) {
      mean /= count;
      const Eigen::Matrix2d cov = scatter / count - mean * mean.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      // A line, not a corner or a scatter of speckles.
      if (eig.eigenvalues()(0) < 0.1 * eig.eigenvalues()(1)) normal = eig.eigenvectors().col(0);
    }
    out->push_back({p, normal});
  }
}

const ScanLocalizer::OutlinePoint* ScanLocalizer::nearest(const Eigen::Vector2d& x, double within_m, std::size_t among) const {
  const OutlinePoint* best = nullptr;
  double best_d2 = within_m * within_m;
  const double b = config_.max_correspondence_m;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const auto it = buckets_.find(bucket_of(x + Eigen::Vector2d(dx * b, dy * b)));
      if (it == buckets_.end()) continue;
      for (const std::uint32_t k : it->second) {
        if (k >= among) break;  // indices grow along a bucket
        const double d2 = (outline_[k].p - x).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = &outline_[k];
        }
      }
    }
  }
  return best;
}

ScanMatch ScanLocalizer::match(const std::vector<ScanPoint2>& points, drivers::Pose2D* pose) const {
  ScanMatch m;
  // The pairs are found once: the step moves a point a few millimetres, far
  // less than the outline's spacing.
  // A pair is on the same surface: a point of a box's side is not paired
  // with its front near the corner, which would drag the pose round it.
  std::vector<std::pair<const ScanPoint2*, const OutlinePoint*>> pairs;
  const drivers::Pose2D turn{0.0, 0.0, pose->yaw_rad};  // turns a normal into the map
  for (const ScanPoint2& s : points) {
    if (s.n.isZero()) continue;
    const OutlinePoint* q = nearest(drivers::apply(*pose, s.p), config_.max_correspondence_m);
    if (q == nullptr) continue;
    if (std::fabs(drivers::apply(turn, s.n).dot(q->n)) >= kSameSurfaceCos) pairs.emplace_back(&s, q);
  }
  m.pairs = static_cast<int>(pairs.size());
  if (m.pairs < config_.min_pairs) return m;
  const drivers::Pose2D start = *pose;
  for (int it = 0; it < config_.max_iterations; ++it) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const Eigen::Vector2d centre(pose->x_m, pose->y_m);  // the step turns about the robot
    for (const auto& [s, q] : pairs) {
      const Eigen::Vector2d x = drivers::apply(*pose, s->p);
      const double r = q->n.dot(x - q->p);
      const double w = std::fabs(r) <= config_.huber_m ? 1.0 : config_.huber_m / std::fabs(r);
      const Eigen::Vector3d j(q->n.x(), q->n.y(), q->n.dot(perp(x - centre)) / kYawLengthM);
      h += w * j * j.transpose();
      g += w * r * j;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(h);
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double lambda = eig.eigenvalues()(k);
      if (lambda < config_.min_information) continue;  // unconstrained: left as odometry has it
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      step -= (v.dot(g) / lambda) * v;
    }
    pose->x_m += step.x();
    pose->y_m += step.y();
    pose->yaw_rad += step.z() / kYawLengthM;
    if (step.head<2>().norm() < 1e-5 && std::fabs(step.z()) < 1e-5) break;
  }
  double sum = 0.0;
  for (const auto& [s, q] : pairs) sum += std::pow(q->n.dot(drivers::apply(*pose, s->p) - q->p), 2);
  m.rms_m = std::sqrt(sum / static_cast<double>(pairs.size()));
  m.step = drivers::Pose2D{pose->x_m - start.x_m, pose->y_m - start.y_m, drivers::angle_diff(pose->yaw_rad, start.yaw_rad)};
  m.matched = std::hypot(m.step.x_m, m.step.y_m) <= config_.max_step_m && std::fabs(m.step.yaw_rad) <= config_.max_step_rad;
  if (!m.matched) *pose = start;
  return m;
}

std::size_t ScanLocalizer::draw(const std::vector<ScanPoint2>& points, const drivers::Pose2D& pose, double apart_m) {
  std::size_t added = 0;
  const std::size_t before = outline_.size();  // `apart_m` from these; the scan's own points only a cell apart
  const drivers::Pose2D turn{0.0, 0.0, pose.yaw_rad};
  for (const ScanPoint2& s : points) {
    if (outline_.size() >= config_.max_outline_points) break;
    if (s.n.isZero()) continue;  // an outline point is matched along its normal
    const Eigen::Vector2d x = drivers::apply(pose, s.p);
    if (nearest(x, config_.cell_m) != nullptr) continue;
    if (apart_m > config_.cell_m && nearest(x, apart_m, before) != nullptr) continue;
    outline_.push_back({x, drivers::apply(turn, s.n)});
    buckets_[bucket_of(x)].push_back(static_cast<std::uint32_t>(outline_.size() - 1));
    ++added;
  }
  return added;
}

ScanMatch ScanLocalizer::add_scan(const drivers::LaserScan& scan, const drivers::Pose2D& odom) {
  ScanMatch m;
  if (!config_.enabled || std::fabs(scan.pitch_rad) > kLevelRad) return m;
  scan_points(scan, &points_);
  drivers::Pose2D pose = corrected(odom);
  if (!outline_.empty()) {
    m = match(points_, &pose);
    if (m.matched) {
      correction_ = drivers::compose(pose, drivers::inverse(odom));
      correction_.yaw_rad = drivers::wrap_angle(correction_.yaw_rad);
    } else if (m.pairs >= config_.min_pairs) {
      return m;  // it disagrees with the outline by more than a scan's drift: draw nothing from it
    }
  }
  // Matched: its points fill the outline in. Unmatched for want of pairs
  // (the first scan, a new view, an object too small to match on): drawn
  // where odometry and the last correction put it, but only what is new,
  // farther from the outline than a pair could be, so that a surface seen
  // again with the drift since is not drawn again beside itself.
  m.added = draw(points_, pose, m.matched ? config_.cell_m : config_.max_correspondence_m);
  return m;
}

}  // namespace nav
