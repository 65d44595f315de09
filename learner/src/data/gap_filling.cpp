#include "learner/data/gap_filling.hpp"

#include <algorithm>
#include <cmath>

#include "learner/distributions/beta_distribution.hpp"

namespace learner {
namespace {

constexpr int K = kDrivingPointSize;

double seconds(std::int64_t ms) { return static_cast<double>(ms) / 1000.0; }

// The index range [first, last] of the vehicle that sparse point `k` belongs to.
void vehicle_range(const std::vector<ExpertPoint>& p, std::size_t k, std::size_t* first, std::size_t* last) {
  *first = k;
  while (*first > 0 && p[*first - 1].ordinal == p[k].ordinal) --*first;
  *last = k;
  while (*last + 1 < p.size() && p[*last + 1].ordinal == p[k].ordinal) ++*last;
}

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Fritsch-Carlson slopes of the route positions of points [first, last] (as SciPy's PchipInterpolator sets them).
std::vector<double> pchip_slopes(const std::vector<ExpertPoint>& p, std::size_t first, std::size_t last) {
  const std::size_t n = last - first + 1;
  std::vector<double> h(n - 1), d(n - 1), m(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = seconds(p[first + k + 1].time_ms - p[first + k].time_ms);
    d[k] = (p[first + k + 1].route_m - p[first + k].route_m) / h[k];
  }
  if (n == 2) {
    m[0] = m[1] = d[0];
    return m;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (d[k - 1] * d[k] <= 0.0) continue;
    const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
    m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
  }
  const auto end_slope = [](double h0, double h1, double d0, double d1) {
    double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (sign(s) != sign(d0)) {
      s = 0.0;
    } else if (sign(d0) != sign(d1) && std::fabs(s) > 3.0 * std::fabs(d0)) {
      s = 3.0 * d0;
    }
    return s;
  };
  m[0] = end_slope(h[0], h[1], d[0], d[1]);
  m[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}

// Smoothed position and speed at every step from the vehicle's first to its last point (points [first, last]).
std::vector<RecoveredPoint> kalman_smooth(const std::vector<ExpertPoint>& p, std::size_t first, std::size_t last,
                                          std::int64_t interval_ms, const KalmanNoise& noise) {
  const std::int64_t t0 = p[first].time_ms;
  const std::size_t n = static_cast<std::size_t>((p[last].time_ms - t0) / interval_ms) + 1;
  struct Gaussian {
    double x[2];
    double p00, p01, p11;
  };
  std::vector<Gaussian> filtered(n), predicted(n);
  const double rp = noise.position_sd_m * noise.position_sd_m, rv = noise.speed_sd_mps * noise.speed_sd_mps;
  const double dt = seconds(interval_ms), q = noise.acceleration_density;
  std::size_t next = first;
  for (std::size_t k = 0; k < n; ++k) {
    Gaussian g;
    if (k == 0) {
      g = {{p[first].route_m, p[first].speed_mps}, rp, 0.0, rv};
      ++next;
    } else {
      const Gaussian& f = filtered[k - 1];
      // x' = F x, P' = F P F^T + Q with F = [[1, dt], [0, 1]].
      g.x[0] = f.x[0] + dt * f.x[1];
      g.x[1] = f.x[1];
      g.p00 = f.p00 + 2.0 * dt * f.p01 + dt * dt * f.p11 + q * dt * dt * dt / 3.0;
      g.p01 = f.p01 + dt * f.p11 + q * dt * dt / 2.0;
      g.p11 = f.p11 + q * dt;
      predicted[k] = g;
      const std::int64_t t = t0 + static_cast<std::int64_t>(k) * interval_ms;
      if (next <= last && p[next].time_ms == t) {
        // Update with z = (position, speed), H = I, R = diag(rp, rv).
        const double s00 = g.p00 + rp, s01 = g.p01, s11 = g.p11 + rv;
        const double det = s00 * s11 - s01 * s01;
        const double i00 = s11 / det, i01 = -s01 / det, i11 = s00 / det;
        const double k00 = g.p00 * i00 + g.p01 * i01, k01 = g.p00 * i01 + g.p01 * i11;
        const double k10 = g.p01 * i00 + g.p11 * i01, k11 = g.p01 * i01 + g.p11 * i11;
        const double y0 = p[next].route_m - g.x[0], y1 = p[next].speed_mps - g.x[1];
        Gaussian u;
        u.x[0] = g.x[0] + k00 * y0 + k01 * y1;
        u.x[1] = g.x[1] + k10 * y0 + k11 * y1;
        u.p00 = (1.0 - k00) * g.p00 - k01 * g.p01;
        u.p01 = (1.0 - k00) * g.p01 - k01 * g.p11;
        u.p11 = -k10 * g.p01 + (1.0 - k11) * g.p11;
        g = u;
        ++next;
      }
    }
    filtered[k] = g;
  }
  // Rauch-Tung-Striebel: x_s(k) = x_f(k) + C (x_s(k+1) - x_p(k+1)), C = P_f(k) F^T P_p(k+1)^-1.
  std::vector<RecoveredPoint> out(n);
  double s0 = filtered[n - 1].x[0], s1 = filtered[n - 1].x[1];
  out[n - 1] = {s0, s1};
  for (std::size_t k = n - 1; k-- > 0;) {
    const Gaussian& f = filtered[k];
    const Gaussian& pr = predicted[k + 1];
    // P_f F^T = [[p00 + dt p01, p01], [p01 + dt p11, p11]].
    const double a00 = f.p00 + dt * f.p01, a01 = f.p01, a10 = f.p01 + dt * f.p11, a11 = f.p11;
    const double det = pr.p00 * pr.p11 - pr.p01 * pr.p01;
    const double i00 = pr.p11 / det, i01 = -pr.p01 / det, i11 = pr.p00 / det;
    const double c00 = a00 * i00 + a01 * i01, c01 = a00 * i01 + a01 * i11;
    const double c10 = a10 * i00 + a11 * i01, c11 = a10 * i01 + a11 * i11;
    const double d0 = s0 - pr.x[0], d1 = s1 - pr.x[1];
    s0 = f.x[0] + c00 * d0 + c01 * d1;
    s1 = f.x[1] + c10 * d0 + c11 * d1;
    out[k] = {s0, s1};
  }
  return out;
}

}  // namespace

kernel::Expected<std::vector<RecoveredPoint>> fill_positions(const std::string& method,
                                                             const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                                             const KalmanNoise& noise) {
  if (method != "linear" && method != "pchip" && method != "kalman") {
    return kernel::Error{"--method " + method + ": expected linear, pchip, kalman or indnet"};
  }
  const std::vector<ExpertPoint>& p = sparse.points;
  std::vector<RecoveredPoint> out(gaps.queries.size());
  // Per vehicle (queries come vehicle by vehicle), the slopes or the smoothed track, computed once.
  std::size_t cached_first = p.size();
  std::vector<double> slopes;
  std::vector<RecoveredPoint> smoothed;
  for (std::size_t q = 0; q < gaps.queries.size(); ++q) {
    const InterpolationPlace& w = gaps.queries.places[q];
    const ExpertPoint& a = p[w.start];
    const ExpertPoint& b = p[w.end];
    const double h = seconds(b.time_ms - a.time_ms), s = seconds(w.time_ms - a.time_ms) / h;
    if (method == "linear") {
      const double v = (b.route_m - a.route_m) / h;
      out[q] = {a.route_m + v * h * s, v};
      continue;
    }
    std::size_t first = 0, last = 0;
    vehicle_range(p, w.start, &first, &last);
    if (first != cached_first) {
      cached_first = first;
      if (method == "pchip") slopes = pchip_slopes(p, first, last);
      if (method == "kalman") smoothed = kalman_smooth(p, first, last, gaps.interval_ms, noise);
    }
    if (method == "pchip") {
      const double m0 = slopes[w.start - first] * h, m1 = slopes[w.end - first] * h;
      const double s2 = s * s, s3 = s2 * s;
      const double r =
          (2 * s3 - 3 * s2 + 1) * a.route_m + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * b.route_m + (s3 - s2) * m1;
      const double dr = ((6 * s2 - 6 * s) * a.route_m + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * b.route_m +
                         (3 * s2 - 2 * s) * m1) /
                        h;
      out[q] = {r, dr};
    } else {
      out[q] = smoothed[static_cast<std::size_t>((w.time_ms - p[first].time_ms) / gaps.interval_ms)];
    }
  }
  return out;
}

Eigen::MatrixXd linear_driving_points(const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                      double speed_scale_mps) {
  const Eigen::MatrixXd anchors = expert_driving_points(sparse, speed_scale_mps);
  Eigen::MatrixXd out(K, static_cast<Eigen::Index>(gaps.queries.size()));
  for (std::size_t q = 0; q < gaps.queries.size(); ++q) {
    const InterpolationPlace& w = gaps.queries.places[q];
    const double s = static_cast<double>(w.time_ms - w.start_ms) / static_cast<double>(w.end_ms - w.start_ms);
    out.col(static_cast<Eigen::Index>(q)) =
        (1.0 - s) * anchors.col(static_cast<Eigen::Index>(w.start)) + s * anchors.col(static_cast<Eigen::Index>(w.end));
  }
  return out;
}

std::vector<RecoveredPoint> positions_of_points(const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                                const Eigen::MatrixXd& points) {
  const std::vector<ExpertPoint>& p = sparse.points;
  const double speed_unit = kernel::kSpeedNormalisation;
  std::vector<RecoveredPoint> out(gaps.queries.size());
  for (std::size_t q = 0; q < gaps.queries.size();) {
    // The queries of one gap are consecutive.
    const InterpolationPlace& w = gaps.queries.places[q];
    std::size_t end = q;
    while (end < gaps.queries.size() && gaps.queries.places[end].start == w.start) ++end;
    const ExpertPoint& a = p[w.start];
    const ExpertPoint& b = p[w.end];
    std::vector<double> travelled(end - q);
    double s = 0.0, v = a.speed_mps;
    std::int64_t t = a.time_ms;
    for (std::size_t k = q; k < end; ++k) {
      const double speed = speed_unit * denormalise_entry(1, points(1, static_cast<Eigen::Index>(k)));
      s += 0.5 * (v + speed) * seconds(gaps.queries.places[k].time_ms - t);
      v = speed;
      t = gaps.queries.places[k].time_ms;
      travelled[k - q] = s;
      out[k].speed_mps = speed;
    }
    const double total = s + 0.5 * (v + b.speed_mps) * seconds(b.time_ms - t);
    for (std::size_t k = q; k < end; ++k) {
      const double fraction =
          total > 1e-9 ? travelled[k - q] / total
                       : seconds(gaps.queries.places[k].time_ms - a.time_ms) / seconds(b.time_ms - a.time_ms);
      out[k].route_m = a.route_m + (b.route_m - a.route_m) * fraction;
    }
    q = end;
  }
  return out;
}

ExpertTrajectories filled_expert(const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                 const Eigen::MatrixXd& points, const std::vector<RecoveredPoint>& where,
                                 double speed_scale_mps) {
  ExpertTrajectories out;
  out.points = sparse.points;
  for (std::size_t q = 0; q < gaps.queries.size(); ++q) {
    const InterpolationPlace& w = gaps.queries.places[q];
    ExpertPoint e;
    e.ordinal = w.ordinal;
    e.time_ms = w.time_ms;
    e.drivable = sparse.points[w.start].drivable;
    e.route_m = where[q].route_m;
    e.speed_mps = where[q].speed_mps;
    for (int k = 0; k < kernel::kFeatureCount; ++k) {
      e.features[k] = static_cast<float>(denormalise_entry(k, points(k, static_cast<Eigen::Index>(q))));
    }
    e.next_speed_mps = speed_scale_mps * denormalise_entry(K - 1, points(K - 1, static_cast<Eigen::Index>(q)));
    out.points.push_back(e);
  }
  std::stable_sort(out.points.begin(), out.points.end(), [](const ExpertPoint& a, const ExpertPoint& b) {
    return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
  });
  return out;
}

RecoveryError recovery_error(const ExpertGaps& gaps, const std::vector<RecoveredPoint>& recovered,
                             const ExpertTrajectories& dense) {
  RecoveryError e;
  double sp = 0.0, sv = 0.0;
  const std::vector<ExpertPoint>& d = dense.points;
  for (std::size_t q = 0; q < gaps.queries.size(); ++q) {
    const InterpolationPlace& w = gaps.queries.places[q];
    const auto at = std::lower_bound(d.begin(), d.end(), w, [](const ExpertPoint& p, const InterpolationPlace& x) {
      return p.ordinal != x.ordinal ? p.ordinal < x.ordinal : p.time_ms < x.time_ms;
    });
    if (at == d.end() || at->ordinal != w.ordinal || at->time_ms != w.time_ms) continue;
    sp += (recovered[q].route_m - at->route_m) * (recovered[q].route_m - at->route_m);
    sv += (recovered[q].speed_mps - at->speed_mps) * (recovered[q].speed_mps - at->speed_mps);
    ++e.points;
  }
  if (e.points > 0) {
    e.position_m = std::sqrt(sp / static_cast<double>(e.points));
    e.speed_mps = std::sqrt(sv / static_cast<double>(e.points));
  }
  return e;
}

}  // namespace learner
