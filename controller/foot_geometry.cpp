#include "controller/foot_geometry.h"

namespace biped::controller {

FootGeometry FootGeometry::of(const RobotModel& model) {
  FootGeometry g;
  for (int f = 0; f < 2; ++f) {
    const Frame& sole = model.frame(f == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    const Frame& ft = model.frame(f == kRight ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    g.X_sole_ft[static_cast<std::size_t>(f)] = sole.X_LF.inverse() * ft.X_LF;
    g.ankle_in_sole_m[static_cast<std::size_t>(f)] = sole.X_LF.inverse().translation();
    for (const Geometry& c : model.links[static_cast<std::size_t>(sole.link)].collisions) {
      if (c.type == Geometry::Type::kBox) {
        g.sole_half_length_m = 0.5 * c.box_size_m.x();
        g.sole_half_width_m = 0.5 * c.box_size_m.y();
      }
    }
  }
  g.X_BI = model.frame(FrameNames::kImu).X_LF;
  g.foot_mass_kg = model.links[static_cast<std::size_t>(model.frame(FrameNames::kRightSole).link)].mass_kg;
  g.total_mass_kg = model.total_mass_kg();
  return g;
}

ConvexPolygon FootGeometry::sole_polygon(const Eigen::Vector3d& sole_m, double margin_m) const {
  return ConvexPolygon::rectangle(sole_m.head<2>(), sole_half_length_m - margin_m, sole_half_width_m - margin_m);
}

}  // namespace biped::controller
