#pragma once
// Neighbour queries for the fused-cloud cycle and the detector (internal to
// perception/src; PCL templates stay out of the public headers).
//
// Why not PCL's kd-tree everywhere: Debian's PCL 1.13 runs each FLANN query
// inside `#pragma omp parallel num_threads(1)`, and that region costs about
// 2.7 us per query on the 2-core machine the benches run on, eight times
// the 0.35 us of the search itself (measured on 2000 points; the same
// FLANN code compiled without OpenMP). Algorithm 1 and 2 make 10^5 to 10^6
// queries per cycle (SOR's k-NN per stereo point, the laser's priority and
// the correspondence check per point, ICP's and the clustering's per voxel),
// so the kd-tree alone would take seconds. The queries they make are of two
// simple kinds, answered here exactly and without threads:
// - fixed radius (within r, or the nearest within r): RadiusGrid, a hash of
//   cubic cells of edge 2r, where a query looks at the 2 x 2 x 2 cells on
//   its side of its own cell. GridSearch puts it behind PCL's
//   pcl::search::KdTree interface, so that PCL's IterativeClosestPoint and
//   EuclideanClusterExtraction use it.
// - k nearest in an organized stereo cloud: WindowKnn, the k nearest among
//   the pixels of a window around the query (what SOR needs to tell an
//   isolated speckle from a surface), for a StatisticalOutlierRemoval with
//   PCL's statistics (PCL 1.13's does not take another searcher).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/search/search.h>

#include <Eigen/Core>
#include <xmmintrin.h>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace perception::detail {

// std::floor(v) as an integer, without libm's floor (a call through the PLT
// per coordinate: the baseline x86-64 the project builds for has no SSE4.1
// roundsd). The same value for every finite v in int64's range, which is
// std::floor's domain here too.
inline std::int64_t floor_to_int(double v) {
  const auto t = static_cast<std::int64_t>(v);  // toward zero
  return t - static_cast<std::int64_t>(static_cast<double>(t) > v);
}

using Point = pcl::PointXYZRGB;
using PointCloud = pcl::PointCloud<Point>;

// Exact fixed-radius neighbour queries (distance <= radius) over a cloud or
// a subset of it. Deterministic: candidates are visited in a fixed order.
class RadiusGrid {
 public:
  RadiusGrid() = default;
  // Cells of edge cell_per_radius * radius: 2 suits sparse clouds (a query
  // looks at 1 to 8 cells), 1 dense ones where a query returns many points
  // (8 to 27 smaller cells, less than half the volume to scan).
  RadiusGrid(const PointCloud& cloud, double radius, const pcl::Indices* subset = nullptr, double cell_per_radius = 2.0) {
    build(cloud, radius, subset, cell_per_radius);
  }

  void build(const PointCloud& cloud, double radius, const pcl::Indices* subset = nullptr, double cell_per_radius = 2.0) {
    radius_ = static_cast<float>(radius);
    inv_cell_ = 1.0 / (cell_per_radius * radius);
    const std::size_t n = subset ? subset->size() : cloud.size();
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    keyed.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = static_cast<std::uint32_t>(subset ? (*subset)[k] : static_cast<pcl::index_t>(k));
      const Point& p = cloud[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      const auto c = cell(p.x, p.y, p.z);
      keyed.emplace_back(key(c[0], c[1], c[2]), i);
    }
    std::sort(keyed.begin(), keyed.end());
    points_.clear();
    points_.reserve(keyed.size());
    for (const auto& [k, i] : keyed) points_.push_back({cloud[i].x, cloud[i].y, cloud[i].z, i});
    // Open addressing, at most half full.
    std::size_t cells = 0;
    for (std::size_t a = 0; a < keyed.size(); ++a) cells += (a == 0 || keyed[a].first != keyed[a - 1].first);
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * cells));
    shift_ = 64 - std::countr_zero(capacity);
    slots_.assign(capacity, Slot{kEmpty, 0, 0});
    for (std::size_t a = 0; a < keyed.size();) {
      std::size_t b = a;
      while (b < keyed.size() && keyed[b].first == keyed[a].first) ++b;
      std::size_t s = slot_of(keyed[a].first);
      while (slots_[s].key != kEmpty) s = (s + 1) & (capacity - 1);
      slots_[s] = Slot{keyed[a].first, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)};
      a = b;
    }
  }

  double radius() const { return radius_; }
  std::size_t size() const { return points_.size(); }

  // Calls f(cloud index, squared distance) for every point within r of q
  // (any r; the cells looked at are those the sphere's bounding box meets).
  template <class F>
  void for_each_within(float qx, float qy, float qz, float r, F&& f) const {
    visit_within(qx, qy, qz, r, [&f](std::uint32_t index, float d2) {
      f(index, d2);
      return false;
    });
  }

  // Stops at the first point found: the laser's priority and the
  // correspondence check ask this of every point, and on a surface the
  // first cell looked at usually answers it.
  bool any_within(float qx, float qy, float qz, float r) const {
    const Query q(qx, qy, qz);
    const __m128 r2 = _mm_set1_ps(r * r);
    return walk_cells(qx, qy, qz, r, [&](std::uint32_t begin, std::uint32_t end) {
      std::uint32_t k = begin;
      for (; k + 4 <= end; k += 4) {
        if (_mm_movemask_ps(_mm_cmple_ps(q.d2(&points_[k]), r2)) != 0) return true;
      }
      for (; k < end; ++k) {
        if (q.d2(points_[k]) <= r * r) return true;
      }
      return false;
    });
  }

  // The nearest point within `radius`, or -1. Ties go to the lower index.
  // First within a quarter of the radius, then half, then all of it, each
  // wider search only when the narrower found nothing (fewer, nearer cells:
  // once ICP is close its nearest neighbours are a voxel away). Exact: a
  // point found within rho is nearer than any outside rho, and one at the
  // same distance is within rho too.
  std::int64_t nearest(float qx, float qy, float qz, float* d2_out) const {
    std::int64_t best = -1;
    float best_d2 = std::numeric_limits<float>::infinity();
    const Query q(qx, qy, qz);
    const auto keep = [&](const Entry& e, float d2) {
      if (d2 < best_d2 || (d2 == best_d2 && static_cast<std::int64_t>(e.index) < best)) best = e.index, best_d2 = d2;
    };
    // What for_each_within(rho, keep) did, four entries at a time: lanes
    // neither within rho nor as near as the best so far cannot be kept (the
    // best only gets nearer), the others go to keep in their order.
    const auto pass = [&](float rho) {
      const float rho2 = rho * rho;
      walk_cells(qx, qy, qz, rho, [&](std::uint32_t begin, std::uint32_t end) {
        std::uint32_t k = begin;
        for (; k + 4 <= end; k += 4) {
          const __m128 d2 = q.d2(&points_[k]);
          if (_mm_movemask_ps(_mm_cmple_ps(d2, _mm_set1_ps(std::min(rho2, best_d2)))) == 0) continue;
          alignas(16) float d[4];
          _mm_store_ps(d, d2);
          for (std::uint32_t l = 0; l < 4; ++l) {
            if (d[l] <= rho2) keep(points_[k + l], d[l]);
          }
        }
        for (; k < end; ++k) {
          const float d2 = q.d2(points_[k]);
          if (d2 <= rho2) keep(points_[k], d2);
        }
        return false;
      });
    };
    pass(0.25f * radius_);
    if (best < 0) pass(0.5f * radius_);
    if (best < 0) pass(radius_);
    if (d2_out) *d2_out = best_d2;
    return best;
  }

  // The cells the sphere's bounding box meets, in a fixed order; stop(index,
  // squared distance) returning true ends the walk (and makes this true).
  template <class Stop>
  bool visit_within(float qx, float qy, float qz, float r, Stop&& stop) const {
    const Query q(qx, qy, qz);
    const float r2 = r * r;
    return walk_cells(qx, qy, qz, r, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) {
        const float d2 = q.d2(points_[k]);
        if (d2 <= r2 && stop(points_[k].index, d2)) return true;
      }
      return false;
    });
  }

 private:
  struct Entry {
    float x, y, z;
    std::uint32_t index;
  };
  static_assert(sizeof(Entry) == 16, "four entries are four SSE registers");

  // A query point's squared distances, to one entry or to four at once; the
  // four lanes are the one-entry expression's operations in its order (no
  // FMA in the x86-64 baseline), so the same floats bit for bit. The cell
  // scans of ICP's nearest and of any_within were 14 % of a viewpoint run.
  struct Query {
    Query(float qx, float qy, float qz) : x(qx), y(qy), z(qz), vx(_mm_set1_ps(qx)), vy(_mm_set1_ps(qy)), vz(_mm_set1_ps(qz)) {}
    float d2(const Entry& e) const {
      const float dx = e.x - x, dy = e.y - y, dz = e.z - z;
      return dx * dx + dy * dy + dz * dz;
    }
    __m128 d2(const Entry* e) const {
      __m128 a = _mm_loadu_ps(&e[0].x), b = _mm_loadu_ps(&e[1].x), c = _mm_loadu_ps(&e[2].x), d = _mm_loadu_ps(&e[3].x);
      _MM_TRANSPOSE4_PS(a, b, c, d);  // a: the x's, b: the y's, c: the z's
      const __m128 dx = _mm_sub_ps(a, vx), dy = _mm_sub_ps(b, vy), dz = _mm_sub_ps(c, vz);
      return _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    }
    float x, y, z;
    __m128 vx, vy, vz;
  };

  // visit(begin, end) for the slice of points_ of each cell the sphere's
  // bounding box meets, in a fixed order, until one returns true.
  template <class Visit>
  bool walk_cells(float qx, float qy, float qz, float r, Visit&& visit) const {
    if (points_.empty()) return false;
    const double rr = static_cast<double>(r);
    const auto lo = [&](float q) { return floor_to_int((static_cast<double>(q) - rr) * inv_cell_); };
    const auto hi = [&](float q) { return floor_to_int((static_cast<double>(q) + rr) * inv_cell_); };
    const std::int64_t x0 = lo(qx), x1 = hi(qx), y0 = lo(qy), y1 = hi(qy), z0 = lo(qz), z1 = hi(qz);
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        for (std::int64_t cz = z0; cz <= z1; ++cz) {
          const Slot* slot = find(key(cx, cy, cz));
          if (slot && visit(slot->begin, slot->end)) return true;
        }
      }
    }
    return false;
  }

  struct Slot {
    std::uint64_t key;
    std::uint32_t begin, end;  // slice of points_
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::array<std::int64_t, 3> cell(float x, float y, float z) const {
    return {floor_to_int(x * inv_cell_), floor_to_int(y * inv_cell_), floor_to_int(z * inv_cell_)};
  }
  // 21 bits per axis: +-10^6 cells, +-100 km at r = 5 cm. Never kEmpty.
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t kOffset = 1 << 20;
    constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
    return ((static_cast<std::uint64_t>(x + kOffset) & kMask) << 42) |
           ((static_cast<std::uint64_t>(y + kOffset) & kMask) << 21) | (static_cast<std::uint64_t>(z + kOffset) & kMask);
  }
  std::size_t slot_of(std::uint64_t k) const { return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ULL) >> shift_); }
  const Slot* find(std::uint64_t k) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = slot_of(k);; s = (s + 1) & mask) {
      if (slots_[s].key == k) return &slots_[s];
      if (slots_[s].key == kEmpty) return nullptr;
    }
  }

  float radius_ = 0.0f;
  double inv_cell_ = 1.0;
  int shift_ = 60;
  std::vector<Entry> points_;  // sorted by cell
  std::vector<Slot> slots_;
};

// A RadiusGrid behind PCL's kd-tree interface, for PCL's ICP (1-nearest
// queries) and Euclidean clustering (radius queries) with a known largest
// radius. nearestKSearch answers k = 1 only, and when nothing is within
// the radius reports one neighbour at infinite distance, which ICP's
// max-correspondence check then drops.
class GridSearch : public pcl::search::KdTree<Point> {
 public:
  explicit GridSearch(double max_radius, double cell_per_radius = 2.0)
      : pcl::search::KdTree<Point>(false), max_radius_(max_radius), cell_per_radius_(cell_per_radius) {}
  using pcl::search::KdTree<Point>::nearestKSearch;
  using pcl::search::KdTree<Point>::radiusSearch;

  void setInputCloud(const PointCloudConstPtr& cloud, const IndicesConstPtr& indices = IndicesConstPtr()) override {
    input_ = cloud;
    indices_ = indices;
    grid_.build(*cloud, max_radius_, indices.get(), cell_per_radius_);
  }

  int nearestKSearch(const Point& p, int k, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const override {
    if (k != 1) throw std::logic_error("GridSearch: only 1-nearest queries");
    float d2 = 0.0f;
    const std::int64_t i = grid_.nearest(p.x, p.y, p.z, &d2);
    k_indices.assign(1, i < 0 ? 0 : static_cast<pcl::index_t>(i));
    k_sqr_distances.assign(1, i < 0 ? std::numeric_limits<float>::infinity() : d2);
    return 1;
  }

  int radiusSearch(const Point& p, double radius, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                   unsigned int max_nn = 0) const override {
    k_indices.clear();
    k_sqr_distances.clear();
    grid_.for_each_within(p.x, p.y, p.z, static_cast<float>(radius), [&](std::uint32_t i, float d2) {
      k_indices.push_back(static_cast<pcl::index_t>(i));
      k_sqr_distances.push_back(d2);
    });
    if (sorted_results_ || (max_nn > 0 && k_indices.size() > max_nn)) {
      std::vector<std::size_t> order(k_indices.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const float da = k_sqr_distances[a], db = k_sqr_distances[b];
        return da < db || (da == db && k_indices[a] < k_indices[b]);
      });
      if (max_nn > 0 && order.size() > max_nn) order.resize(max_nn);
      pcl::Indices indices;
      std::vector<float> d2;
      for (std::size_t o : order) indices.push_back(k_indices[o]), d2.push_back(k_sqr_distances[o]);
      k_indices = std::move(indices);
      k_sqr_distances = std::move(d2);
    }
    return static_cast<int>(k_indices.size());
  }

  const RadiusGrid& grid() const { return grid_; }

 private:
  double max_radius_;
  double cell_per_radius_;
  RadiusGrid grid_;
};

// The mean distance of an organized cloud's point to its k nearest
// neighbours (3D distance) among the finite points of a window of pixels
// around it: a surface's neighbours are its neighbouring pixels, a speckle's
// pixel neighbours are far from it in depth. The window grows (5, 7, 11, 17
// pixels wide) until it holds k points besides the query; neighbours still
// missing then count as 1 m away (the point is isolated).
class WindowKnn {
 public:
  explicit WindowKnn(const PointCloud& organized)
      : width_(static_cast<std::int64_t>(organized.width)), height_(static_cast<std::int64_t>(organized.height)) {
    // x, y and z as planes (12 bytes a pixel, not PCL's 32): the windows
    // overlap, so the image stays in cache, and mean_distance4 loads four
    // neighbouring pixels' coordinates at once. And which pixels have depth.
    for (int c = 0; c < 3; ++c) plane_[c].resize(organized.size());
    finite_.resize(organized.size());
    for (std::size_t i = 0; i < organized.size(); ++i) {
      const Point& p = organized[i];
      plane_[0][i] = p.x, plane_[1][i] = p.y, plane_[2][i] = p.z;
      finite_[i] = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }
  }

  // Whether mean_distance4 answers for the four pixels from `index` on:
  // they lie in one row, each 5 x 5 window inside the image and all its
  // pixels with depth, and k leaves at most four of a window's 24 others
  // out (the window is then the first and only one mean_distance looks at).
  bool four_full_windows(std::size_t index, int k) const {
    if (k < 20 || k > 24) return false;
    const auto i = static_cast<std::int64_t>(index);
    const std::int64_t u0 = i % width_, v0 = i / width_;
    if (u0 < 2 || u0 + 3 + 2 >= width_ || v0 < 2 || v0 + 2 >= height_) return false;
    for (std::int64_t v = v0 - 2; v <= v0 + 2; ++v) {
      const std::uint8_t* row = &finite_[static_cast<std::size_t>(v * width_ + u0 - 2)];
      for (int u = 0; u < 8; ++u) {
        if (row[u] == 0) return false;
      }
    }
    return true;
  }

  // mean_distance for four neighbouring pixels at once, one SSE lane each,
  // every lane the scalar path's operations in its order (no FMA in the
  // x86-64 baseline, sqrtps and min/max as exact as their scalar forms, no
  // signed zeros among the distances), so the same values bit for bit:
  // SOR's largest cost, the scalar path's dependency chains, spread over
  // four. Only where four_full_windows(index, k).
  void mean_distance4(std::size_t index, int k, double out[4]) const {
    const auto w = static_cast<std::size_t>(width_);
    const __m128 qx = _mm_loadu_ps(&plane_[0][index]), qy = _mm_loadu_ps(&plane_[1][index]), qz = _mm_loadu_ps(&plane_[2][index]);
    __m128 s0 = _mm_setzero_ps(), s1 = _mm_setzero_ps();
    __m128 l0 = _mm_setzero_ps(), l1 = _mm_setzero_ps(), l2 = _mm_setzero_ps(), l3 = _mm_setzero_ps();
    std::size_t j = 0;
    for (std::size_t v = index / w - 2; v <= index / w + 2; ++v) {
      for (std::size_t u = index % w - 2; u <= index % w + 2; ++u, ++j) {
        const std::size_t p = v * w + u;
        const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&plane_[0][p]), qx);
        const __m128 dy = _mm_sub_ps(_mm_loadu_ps(&plane_[1][p]), qy);
        const __m128 dz = _mm_sub_ps(_mm_loadu_ps(&plane_[2][p]), qz);
        const __m128 d = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
        if (j & 1) s1 = _mm_add_ps(s1, d);
        else s0 = _mm_add_ps(s0, d);
        // std::max(l, t) and std::min(l, t) of the scalar network, as
        // maxps(t, l) and minps(t, l): both return l when equal.
        __m128 t = d, a = _mm_max_ps(t, l0);
        t = _mm_min_ps(t, l0), l0 = a;
        a = _mm_max_ps(t, l1), t = _mm_min_ps(t, l1), l1 = a;
        a = _mm_max_ps(t, l2), t = _mm_min_ps(t, l2), l2 = a;
        l3 = _mm_max_ps(t, l3);
      }
    }
    const std::size_t extra = 25 - (static_cast<std::size_t>(k) + 1);
    __m128 total = _mm_add_ps(s0, s1);
    const __m128 largest[4] = {l0, l1, l2, l3};
    for (std::size_t e = 0; e < extra; ++e) total = _mm_sub_ps(total, largest[e]);
    alignas(16) float t4[4];
    _mm_store_ps(t4, total);
    for (int lane = 0; lane < 4; ++lane) out[lane] = (static_cast<double>(t4[lane]) + 0.0) / k;
  }

  double mean_distance(std::size_t index, int k) {
    const auto i = static_cast<std::int64_t>(index);
    const std::int64_t u0 = i % width_, v0 = i / width_;
    const float qx = plane_[0][index], qy = plane_[1][index], qz = plane_[2][index];
    const auto want = static_cast<std::size_t>(k) + 1;  // the query itself comes first, at 0
    std::size_t n = 0;
    for (const std::int64_t half : {2, 3, 5, 8}) {
      n = 0;
      const std::int64_t u_lo = std::max<std::int64_t>(0, u0 - half), u_hi = std::min(width_ - 1, u0 + half);
      for (std::int64_t v = std::max<std::int64_t>(0, v0 - half); v <= std::min(height_ - 1, v0 + half); ++v) {
        const auto row = static_cast<std::size_t>(v * width_);
        const float *xs = &plane_[0][row], *ys = &plane_[1][row], *zs = &plane_[2][row];
        for (std::int64_t u = u_lo; u <= u_hi; ++u) {
          const float dx = xs[u] - qx, dy = ys[u] - qy, dz = zs[u] - qz;
          const float d2 = dx * dx + dy * dy + dz * dz;
          d_[n] = d2;
          n += std::isfinite(d2);  // missing depth is NaN
        }
      }
      if (n >= want) break;
    }
    // The sum of the `want` smallest distances: with a full window that is
    // nearly all of them, so subtract the few largest instead of selecting
    // (kept branch-free: a sorted top four through min/max).
    const std::size_t found = std::min(want, n);
    const std::size_t extra = n - found;
    float total = 0.0f;
    if (extra <= 4) {
      float s0 = 0.0f, s1 = 0.0f;  // two sums: half the dependency chain
      float l0 = 0.0f, l1 = 0.0f, l2 = 0.0f, l3 = 0.0f;  // the largest, descending
      for (std::size_t j = 0; j < n; ++j) {
        const float d = std::sqrt(d_[j]);
        (j & 1 ? s1 : s0) += d;
        float t = d, a = std::max(l0, t);
        t = std::min(l0, t), l0 = a;
        a = std::max(l1, t), t = std::min(l1, t), l1 = a;
        a = std::max(l2, t), t = std::min(l2, t), l2 = a;
        l3 = std::max(l3, t);
      }
      const std::array<float, 4> largest{l0, l1, l2, l3};
      total = s0 + s1;
      for (std::size_t j = 0; j < extra; ++j) total -= largest[j];
    } else {
      const auto end = d_.begin() + static_cast<std::ptrdiff_t>(n);
      std::nth_element(d_.begin(), d_.begin() + static_cast<std::ptrdiff_t>(found - 1), end);
      for (std::size_t j = 0; j < found; ++j) total += std::sqrt(d_[j]);  // the query adds 0
    }
    return (static_cast<double>(total) + static_cast<double>(want - found)) / k;  // missing neighbours at 1 m
  }

 private:
  std::int64_t width_, height_;
  std::array<std::vector<float>, 3> plane_;  // x, y, z per pixel
  std::vector<std::uint8_t> finite_;         // per pixel: has depth
  std::array<float, 17 * 17> d_{};  // the largest window
};

// PCL's StatisticalOutlierRemoval (the same statistics: each point's mean
// distance to its mean_k nearest neighbours; points above the mean of those
// plus stddev_mul sample standard deviations go) on an organized cloud, the
// neighbours from WindowKnn. PCL's own (kd-tree or OrganizedNeighbor
// searcher, not replaceable in 1.13) takes about 300 ms on a 320 x 240
// frame here. Evaluates and returns `indices`; every finite point of the
// cloud may be a neighbour.
inline pcl::Indices organized_statistical_outlier_removal(const PointCloud& organized, const pcl::Indices& indices, int mean_k,
                                                          double stddev_mul) {
  WindowKnn knn(organized);
  std::vector<double> distances(indices.size());
  double sum = 0.0, sq_sum = 0.0;
  for (std::size_t i = 0; i < indices.size();) {
    const auto first = static_cast<std::size_t>(indices[i]);
    if (i + 4 <= indices.size() && static_cast<std::size_t>(indices[i + 3]) == first + 3 &&
        static_cast<std::size_t>(indices[i + 1]) == first + 1 && static_cast<std::size_t>(indices[i + 2]) == first + 2 &&
        knn.four_full_windows(first, mean_k)) {
      knn.mean_distance4(first, mean_k, &distances[i]);
      i += 4;
    } else {
      distances[i] = knn.mean_distance(first, mean_k);
      ++i;
    }
  }
  for (const double d : distances) {  // in index order, as before
    sum += d;
    sq_sum += d * d;
  }
  const auto n = static_cast<double>(indices.size());
  const double mean = sum / n;
  const double variance = n > 1 ? (sq_sum - sum * sum / n) / (n - 1) : 0.0;
  const double threshold = mean + stddev_mul * std::sqrt(std::max(0.0, variance));
  pcl::Indices kept;
  kept.reserve(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (distances[i] <= threshold) kept.push_back(indices[i]);
  }
  return kept;
}

// A voxel grid that remembers which voxel each point fell in (mean point
// per occupied voxel, in order of first occupation). PCL's VoxelGrid keeps
// that only as a dense array over the bounding box (setSaveLeafLayout:
// 384 MB for a kitchen at 2 cm); the detector needs it to cluster the voxels
// and measure the clusters on their points.
//
// With a `priority` predicate, a voxel holding points it accepts keeps the
// mean of those only: CloudFusion::downsample gives the laser's points
// priority in a voxel as Algorithm 1's line 9 does within
// laser_priority_radius, which PCL's VoxelGrid (one mean of all, colours
// averaged) cannot. Also a hash instead of PCL's sort of the voxel indices:
// bench_perception's Cloud_DownsampleAccumulated against ..._PclVoxelGrid.
class SparseVoxels {
 public:
  using Priority = bool (*)(const Point&);
  static constexpr std::uint32_t kNoVoxel = ~std::uint32_t{0};  // voxel_of a non-finite point

  SparseVoxels(const PointCloud& cloud, double leaf, Priority priority = nullptr) {
    const double inv = 1.0 / leaf;
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * cloud.size()));
    const int shift = 64 - std::countr_zero(capacity);
    std::vector<std::uint64_t> keys(capacity, kEmpty);
    std::vector<std::uint32_t> ids(capacity, 0);
    std::vector<Sum> all, preferred;
    voxel_of_.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Point& p = cloud[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        voxel_of_[i] = kNoVoxel;  // no voxel holds it (PCL's VoxelGrid drops it too)
        continue;
      }
      constexpr std::int64_t kOffset = 1 << 20;
      constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
      const auto axis = [&](float c) {
        return static_cast<std::uint64_t>(floor_to_int(static_cast<double>(c) * inv) + kOffset) & kMask;
      };
      const std::uint64_t key = (axis(p.x) << 42) | (axis(p.y) << 21) | axis(p.z);
      std::size_t s = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
      while (keys[s] != kEmpty && keys[s] != key) s = (s + 1) & (capacity - 1);
      if (keys[s] == kEmpty) {
        keys[s] = key;
        ids[s] = static_cast<std::uint32_t>(all.size());
        all.emplace_back();
        if (priority) preferred.emplace_back();
      }
      all[ids[s]].add(p);
      if (priority && priority(p)) preferred[ids[s]].add(p);
      voxel_of_[i] = ids[s];
    }
    means_.reserve(all.size());
    for (std::size_t v = 0; v < all.size(); ++v) means_.push_back(priority && preferred[v].n > 0 ? preferred[v].mean() : all[v].mean());
  }

  const PointCloud& means() const { return means_; }
  PointCloud take_means() { return std::move(means_); }
  const std::vector<std::uint32_t>& voxel_of() const { return voxel_of_; }  // per input point

 private:
  struct Sum {
    double x = 0, y = 0, z = 0, r = 0, g = 0, b = 0;
    std::uint32_t n = 0;
    void add(const Point& p) {
      x += p.x, y += p.y, z += p.z, r += p.r, g += p.g, b += p.b;
      ++n;
    }
    Point mean() const {
      const double k = n;
      Point m;
      m.x = static_cast<float>(x / k), m.y = static_cast<float>(y / k), m.z = static_cast<float>(z / k);
      m.r = static_cast<std::uint8_t>(std::lround(r / k));
      m.g = static_cast<std::uint8_t>(std::lround(g / k));
      m.b = static_cast<std::uint8_t>(std::lround(b / k));
      return m;
    }
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  PointCloud means_;
  std::vector<std::uint32_t> voxel_of_;
};

}  // namespace perception::detail
