#include "controller/support_polygon.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace biped::controller {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Nearest point to p on the segment [a, b].
Eigen::Vector2d nearest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + s * ab;
}

}  // namespace

ConvexPolygon ConvexPolygon::rectangle(const Eigen::Vector2d& centre_m, double half_length_m,
                                       double half_width_m, double yaw_rad) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const Eigen::Vector2d ex(c, s);
  const Eigen::Vector2d ey(-s, c);
  const std::array<Eigen::Vector2d, 4> corners = {
      centre_m - half_length_m * ex - half_width_m * ey,
      centre_m + half_length_m * ex - half_width_m * ey,
      centre_m + half_length_m * ex + half_width_m * ey,
      centre_m - half_length_m * ex + half_width_m * ey};
  return hull(corners.data(), corners.size());
}

ConvexPolygon ConvexPolygon::hull(const Eigen::Vector2d* points_m, std::size_t count) {
  assert(count <= kMaxVertices);
  count = std::min(count, kMaxVertices);
  std::array<Eigen::Vector2d, kMaxVertices> pts;
  for (std::size_t i = 0; i < count; ++i) pts[i] = points_m[i];
  std::sort(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
              return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
            });
  // Drop exact duplicates.
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (n == 0 || pts[i] != pts[n - 1]) pts[n++] = pts[i];
  }
  ConvexPolygon poly;
  if (n <= 2) {
    for (std::size_t i = 0; i < n; ++i) poly.vertices_[i] = pts[i];
    poly.count_ = n;
    return poly;
  }
  // Andrew's monotone chain; the work array holds at most 2 n points.
  std::array<Eigen::Vector2d, 2 * kMaxVertices> h;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = n - 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  --k;  // the last point equals the first
  if (k < 3) k = std::min<std::size_t>(k, 2);  // all collinear: a segment
  for (std::size_t i = 0; i < k; ++i) poly.vertices_[i] = h[i];
  poly.count_ = k;
  return poly;
}

ConvexPolygon ConvexPolygon::hull_of(const ConvexPolygon& a, const ConvexPolygon& b) {
  assert(a.count_ + b.count_ <= kMaxVertices);
  std::array<Eigen::Vector2d, kMaxVertices> pts;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.count_ && n < kMaxVertices; ++i) pts[n++] = a.vertices_[i];
  for (std::size_t i = 0; i < b.count_ && n < kMaxVertices; ++i) pts[n++] = b.vertices_[i];
  return hull(pts.data(), n);
}

bool ConvexPolygon::contains(const Eigen::Vector2d& p_m, double tolerance_m) const {
  if (count_ == 0) return true;
  if (count_ < 3) return distance(p_m) <= tolerance_m;
  for (std::size_t i = 0; i < count_; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % count_];
    const double len = (b - a).norm();
    // Signed distance of p to the edge's line, positive inside (left of a counter-clockwise edge).
    if (cross(a, b, p_m) < -tolerance_m * len) return false;
  }
  return true;
}

double ConvexPolygon::area_m2() const {
  double twice = 0.0;  // shoelace formula over the counter-clockwise vertices
  for (std::size_t i = 0; i < count_; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % count_];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return count_ < 3 ? 0.0 : 0.5 * twice;
}

double ConvexPolygon::distance(const Eigen::Vector2d& p_m) const {
  return (clamp(p_m) - p_m).norm();
}

Eigen::Vector2d ConvexPolygon::clamp(const Eigen::Vector2d& p_m) const {
  if (count_ == 0) return p_m;
  if (count_ == 1) return vertices_[0];
  if (count_ >= 3) {
    bool inside = true;
    for (std::size_t i = 0; i < count_ && inside; ++i) {
      inside = cross(vertices_[i], vertices_[(i + 1) % count_], p_m) >= 0.0;
    }
    if (inside) return p_m;
  }
  Eigen::Vector2d best = vertices_[0];
  double best_d2 = (best - p_m).squaredNorm();
  const std::size_t edges = count_ == 2 ? 1 : count_;
  for (std::size_t i = 0; i < edges; ++i) {
    const Eigen::Vector2d q = nearest_on_segment(p_m, vertices_[i], vertices_[(i + 1) % count_]);
    const double d2 = (q - p_m).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

}  // namespace biped::controller
