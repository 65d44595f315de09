#include "learner/eval/released_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace learner {
namespace {

// One row of one side at a whole second, with its released position.
struct Row {
  std::int64_t second = 0;
  std::uint32_t vehicle = 0;
  std::int64_t lane_order = 0;
  std::uint32_t drivable = 0;
  double position = 0.0;
  double speed_mps = 0.0;
};

// The rows of `tracks` at whole seconds, each with its lane order and released position, by second then vehicle.
std::vector<Row> released_rows(const std::vector<VehicleTrack>& tracks, const std::vector<double>& lane_length_m,
                               const ReleasedUnits& units) {
  std::vector<Row> rows;
  for (const VehicleTrack& t : tracks) {
    std::int64_t order = 0;
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
      const TrajectorySample& s = t.samples[k];
      // A new lane, or the same lane again after a lap of a one-lane ring (the position falls).
      if (k > 0 && (s.drivable != t.samples[k - 1].drivable || s.position_m < t.samples[k - 1].position_m)) ++order;
      if (s.time_ms % 1000 != 0) continue;
      const double road = lane_length_m[s.drivable] * units.road_length_per_m;
      rows.push_back({s.time_ms / 1000, t.vehicle, order, s.drivable,
                      static_cast<double>(order) * road + s.position_m / 1000.0, s.speed_mps});
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.second != b.second ? a.second < b.second : a.vehicle < b.vehicle;
  });
  return rows;
}

// Where a side with no row at this second is read: (its last lane order + 1) x the other side's road, once seen.
double missing_position(const std::map<std::uint32_t, std::int64_t>& last_order, const Row& present,
                        const std::vector<double>& lane_length_m, const ReleasedUnits& units) {
  const auto seen = last_order.find(present.vehicle);
  if (seen == last_order.end()) return 0.0;
  return lane_length_m[present.drivable] * units.road_length_per_m * static_cast<double>(seen->second + 1);
}

// RMSE_pos and RMSE_speed over the seconds [0, episode_s), as rmse_eval and its mean compute them.
std::pair<double, double> released_position_error(const std::vector<VehicleTrack>& expert,
                                                  const std::vector<VehicleTrack>& generated,
                                                  const std::vector<double>& lane_length_m,
                                                  const ReleasedMetricOptions& options) {
  const std::vector<Row> e = released_rows(expert, lane_length_m, options.units);
  const std::vector<Row> g = released_rows(generated, lane_length_m, options.units);
  std::map<std::uint32_t, std::int64_t> last_e, last_g;
  std::size_t ie = 0, ig = 0;
  double pos_sum = 0.0, speed_sum = 0.0;
  for (std::int64_t t = 0; t < options.episode_s; ++t) {
    while (ie < e.size() && e[ie].second < t) ++ie;
    while (ig < g.size() && g[ig].second < t) ++ig;
    const std::size_t e_begin = ie, g_begin = ig;
    std::size_t je = ie, jg = ig;
    double pos_sq = 0.0, speed_sq = 0.0;
    while ((je < e.size() && e[je].second == t) || (jg < g.size() && g[jg].second == t)) {
      const bool has_e = je < e.size() && e[je].second == t;
      const bool has_g = jg < g.size() && g[jg].second == t;
      double pe = 0.0, pg = 0.0, se = 0.0, sg = 0.0;
      if (has_e && has_g && e[je].vehicle == g[jg].vehicle) {
        pe = e[je].position, se = e[je].speed_mps, pg = g[jg].position, sg = g[jg].speed_mps;
        ++je, ++jg;
      } else if (has_e && (!has_g || e[je].vehicle < g[jg].vehicle)) {  // the generated side lacks it
        pe = e[je].position, se = e[je].speed_mps;
        pg = missing_position(last_g, e[je], lane_length_m, options.units);
        ++je;
      } else {  // a generated-only row
        pg = g[jg].position, sg = g[jg].speed_mps;
        pe = missing_position(last_e, g[jg], lane_length_m, options.units);
        ++jg;
      }
      pos_sq += (pe - pg) * (pe - pg);
      speed_sq += (se - sg) * (se - sg);
    }
    const std::size_t m = je - e_begin;  // the expert vehicles at t
    if (m > 0) {
      pos_sum += std::sqrt(pos_sq / static_cast<double>(m));
      speed_sum += std::sqrt(speed_sq / static_cast<double>(m));
    }
    for (std::size_t k = e_begin; k < je; ++k) last_e[e[k].vehicle] = e[k].lane_order;
    for (std::size_t k = g_begin; k < jg; ++k) last_g[g[k].vehicle] = g[k].lane_order;
    ie = je, ig = jg;
  }
  if (options.episode_s <= 0) return {0.0, 0.0};
  const double seconds = static_cast<double>(options.episode_s);
  return {pos_sum / seconds, speed_sum / seconds};
}

// RMSE_time on dense rows: per expert (vehicle, lane) group, the difference of the groups' durations.
double released_dense_time_error(const std::vector<VehicleTrack>& expert, const std::vector<VehicleTrack>& generated,
                                 std::size_t* groups) {
  using Key = std::pair<std::uint32_t, std::uint32_t>;
  using Span = std::pair<std::int64_t, std::int64_t>;
  const auto spans = [](const std::vector<VehicleTrack>& tracks) {
    std::map<Key, Span> out;
    for (const VehicleTrack& t : tracks) {
      for (const TrajectorySample& s : t.samples) {
        const auto [at, fresh] = out.try_emplace({t.vehicle, s.drivable}, Span{s.time_ms, s.time_ms});
        if (!fresh) at->second = {std::min(at->second.first, s.time_ms), std::max(at->second.second, s.time_ms)};
      }
    }
    return out;
  };
  const std::map<Key, Span> e = spans(expert), g = spans(generated);
  double sq = 0.0;
  for (const auto& [key, span] : e) {
    const auto found = g.find(key);
    const std::int64_t generated_ms = found == g.end() ? 0 : found->second.second - found->second.first;
    const double d = static_cast<double>((span.second - span.first) - generated_ms) / 1000.0;
    sq += d * d;
  }
  *groups = e.size();
  return e.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(e.size()));
}

// RMSE_time on sparse rows: per expert vehicle, the RMSE of its timestamps against the generated ones in order.
double released_sparse_time_error(const std::vector<VehicleTrack>& expert, const std::vector<VehicleTrack>& generated) {
  std::map<std::uint32_t, const VehicleTrack*> by_vehicle;
  for (const VehicleTrack& t : generated) {
    if (!t.samples.empty()) by_vehicle[t.vehicle] = &t;
  }
  double sum = 0.0;
  std::size_t vehicles = 0;
  for (const VehicleTrack& t : expert) {
    if (t.samples.empty()) continue;
    std::vector<std::int64_t> te, tg;
    for (const TrajectorySample& s : t.samples) te.push_back(s.time_ms);
    const auto found = by_vehicle.find(t.vehicle);
    if (found == by_vehicle.end()) {
      tg.push_back(*std::min_element(te.begin(), te.end()));
    } else {
      for (const TrajectorySample& s : found->second->samples) tg.push_back(s.time_ms);
    }
    std::sort(te.begin(), te.end());
    std::sort(tg.begin(), tg.end());
    const std::size_t n = std::max(te.size(), tg.size());
    double sq = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = static_cast<double>(te[std::min(k, te.size() - 1)] - tg[std::min(k, tg.size() - 1)]) / 1000.0;
      sq += d * d;
    }
    sum += std::sqrt(sq / static_cast<double>(n));
    ++vehicles;
  }
  return vehicles == 0 ? 0.0 : sum / static_cast<double>(vehicles);
}

}  // namespace

std::vector<double> road_lengths_m(const kernel::Model& model) {
  std::vector<double> out;
  out.reserve(model.drivables.size());
  for (const kernel::Drivable& d : model.drivables) out.push_back(d.length_m);
  return out;
}

std::vector<VehicleTrack> released_sparse(const std::vector<VehicleTrack>& tracks, std::int64_t interval_ms) {
  std::vector<VehicleTrack> out;
  out.reserve(tracks.size());
  for (const VehicleTrack& t : tracks) {
    VehicleTrack kept = t;
    kept.samples.clear();
    const std::size_t n = t.samples.size();
    for (std::size_t k = 0; k < n; ++k) {
      const bool before_gap = k + 1 < n && t.samples[k].time_ms + interval_ms != t.samples[k + 1].time_ms;
      if (k == 0 || k + 1 == n || before_gap) kept.samples.push_back(t.samples[k]);
    }
    out.push_back(std::move(kept));
  }
  return out;
}

ReleasedMetrics released_metrics(const std::vector<VehicleTrack>& expert, const std::vector<VehicleTrack>& generated,
                                 const std::vector<double>& lane_length_m, const ReleasedMetricOptions& options) {
  ReleasedMetrics m;
  std::tie(m.rmse_pos, m.rmse_speed_mps) = released_position_error(expert, generated, lane_length_m, options);
  const std::vector<VehicleTrack> sparse_e = released_sparse(expert, options.interval_ms);
  const std::vector<VehicleTrack> sparse_g = released_sparse(generated, options.interval_ms);
  m.rmse_pos_sparse = released_position_error(sparse_e, sparse_g, lane_length_m, options).first;
  m.rmse_time_dense_s = released_dense_time_error(expert, generated, &m.lane_groups);
  m.rmse_time_sparse_s = released_sparse_time_error(sparse_e, sparse_g);
  for (const VehicleTrack& t : expert) m.expert_vehicles += t.samples.empty() ? 0 : 1;
  return m;
}

}  // namespace learner
