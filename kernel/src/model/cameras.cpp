// Camera zones: 30-75 m before every stop line (signals), at given distances (points), or none; and the keep
// probability of rate:p.
#include "model/builder.hpp"

#include <algorithm>

namespace kernel::model_build {

std::optional<Error> Builder::build_cameras() {
  const CameraOptions& cameras = options_.cameras;
  std::vector<std::vector<CameraZone>> per_drivable(model_.drivables.size());
  if (cameras.kind == CameraOptions::Kind::signals) {
    constexpr double kFar = 75.0;
    constexpr double kNear = 30.0;
    for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
      const Drivable& d = model_.drivables[lane];
      if (d.out_link_count == 0 || model_.drivables[model_.out_links[d.first_out_link]].signal == kNone) continue;
      per_drivable[lane].push_back({lane, std::max(0.0, d.length_m - kFar), std::max(0.0, d.length_m - kNear)});
    }
  } else if (cameras.kind == CameraOptions::Kind::points) {
    for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
      const Drivable& d = model_.drivables[lane];
      for (const double at : cameras.points_m) {
        if (at <= d.length_m) per_drivable[lane].push_back({lane, at, d.length_m});
      }
    }
  }
  model_.camera_keep_probability = cameras.kind == CameraOptions::Kind::rate ? cameras.keep_probability : 0.0;
  model_.drivable_first_zone.clear();
  for (std::uint32_t d = 0; d < model_.drivables.size(); ++d) {
    model_.drivable_first_zone.push_back(static_cast<std::uint32_t>(model_.camera_zones.size()));
    model_.camera_zones.insert(model_.camera_zones.end(), per_drivable[d].begin(), per_drivable[d].end());
  }
  model_.drivable_first_zone.push_back(static_cast<std::uint32_t>(model_.camera_zones.size()));
  return std::nullopt;
}

}  // namespace kernel::model_build
