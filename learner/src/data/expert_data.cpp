#include "learner/data/expert_data.hpp"

#include <algorithm>

#include "learner/distributions/beta_distribution.hpp"

namespace learner {

Eigen::MatrixXd ExpertTrajectories::observations() const {
  Eigen::MatrixXd m(11, static_cast<Eigen::Index>(points.size()));
  for (std::size_t s = 0; s < points.size(); ++s) {
    for (int f = 0; f < 11; ++f) m(f, static_cast<Eigen::Index>(s)) = points[s].features[f];
  }
  return m;
}

std::vector<double> ExpertTrajectories::actions(double speed_scale_mps) const {
  std::vector<double> x;
  x.reserve(points.size());
  for (const ExpertPoint& p : points) x.push_back(clamp_action(p.next_speed_mps / speed_scale_mps));
  return x;
}

std::vector<VehicleTrack> ExpertTrajectories::tracks(const std::vector<std::uint8_t>& completed_ordinals) const {
  std::vector<VehicleTrack> out;
  for (const ExpertPoint& p : points) {
    if (out.empty() || out.back().vehicle != p.ordinal) {
      out.push_back({});
      out.back().vehicle = p.ordinal;
    }
    out.back().samples.push_back({p.time_ms, p.route_m, p.speed_mps, p.drivable, p.position_m});
  }
  for (VehicleTrack& t : out) {
    if (t.vehicle < completed_ordinals.size() && completed_ordinals[t.vehicle] != 0 && !t.samples.empty()) {
      t.completed = true;
      t.travel_time_s = static_cast<double>(t.samples.back().time_ms - t.samples.front().time_ms) / 1000.0;
    }
  }
  return out;
}

}  // namespace learner
