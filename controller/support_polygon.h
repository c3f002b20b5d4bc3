// A small convex polygon in the horizontal plane (the support polygon the ZMP must stay in):
// fixed capacity, no heap, nearest-point clamping. Coordinates are world x, y in metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace biped::controller {

/// Convex polygon, vertices counter-clockwise in the world horizontal plane (x, y in m).
/// An empty polygon means "no constraint": contains() is true and clamp() is the identity.
/// One or two vertices (a point, a segment) are allowed and behave as that point or segment.
class ConvexPolygon {
 public:
  /// Maximum number of vertices, and of input points to hull().
  static constexpr std::size_t kMaxVertices = 32;

  /// The empty polygon (no constraint).
  ConvexPolygon() = default;

  /// Rectangle centred at centre_m (m), half extents along its own x (length) and y (width)
  /// axes (m, >= 0), rotated by yaw_rad about the vertical axis.
  static ConvexPolygon rectangle(const Eigen::Vector2d& centre_m, double half_length_m,
                                 double half_width_m, double yaw_rad = 0.0);

  /// Convex hull of `count` points (m), count <= kMaxVertices (asserted). Collinear and
  /// duplicate points are dropped. Deterministic for a given input order.
  static ConvexPolygon hull(const Eigen::Vector2d* points_m, std::size_t count);

  /// Convex hull of the vertices of two polygons (double support: both soles); their vertex
  /// counts must sum to at most kMaxVertices (asserted).
  static ConvexPolygon hull_of(const ConvexPolygon& a, const ConvexPolygon& b);

  /// Number of vertices.
  std::size_t size() const { return count_; }
  /// True when there is no vertex (no constraint).
  bool empty() const { return count_ == 0; }
  /// Vertex i (m), counter-clockwise order, i < size().
  const Eigen::Vector2d& vertex(std::size_t i) const { return vertices_[i]; }

  /// True when p_m (m) is inside or within tolerance_m (m) of the polygon.
  bool contains(const Eigen::Vector2d& p_m, double tolerance_m = 1e-12) const;

  /// Enclosed area (m^2); 0 for fewer than three vertices.
  double area_m2() const;

  /// Euclidean distance (m) from p_m to the polygon, 0 inside.
  double distance(const Eigen::Vector2d& p_m) const;

  /// The point of the polygon nearest to p_m (m): p_m itself when inside (the Sat() of the
  /// paper's eq. (5)).
  Eigen::Vector2d clamp(const Eigen::Vector2d& p_m) const;

 private:
  std::array<Eigen::Vector2d, kMaxVertices> vertices_{};
  std::size_t count_ = 0;
};

}  // namespace biped::controller
