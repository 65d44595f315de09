#include "learner/nets/reconstruction_discriminator.hpp"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "elementary/activations.hpp"
#include "kernel/observation_features.hpp"
#include "learner/distributions/beta_distribution.hpp"
#include "learner/optim/shuffle.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

constexpr Eigen::Index kPoint = kernel::kFeatureCount + 1;  // features, then the action

// The (features, action) column of expert point `p`.
Eigen::VectorXd point_column(const ExpertPoint& p, double speed_scale_mps) {
  Eigen::VectorXd x(kPoint);
  for (int f = 0; f < kernel::kFeatureCount; ++f) x[f] = p.features[f];
  x[kernel::kFeatureCount] = clamp_action(p.next_speed_mps / speed_scale_mps);
  return x;
}

// The columns of `from` at `order[at, at + m)`.
Eigen::MatrixXd columns(const Eigen::MatrixXd& from, const std::vector<std::size_t>& order, std::size_t at,
                        std::size_t m) {
  Eigen::MatrixXd out(from.rows(), static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < m; ++k)
    out.col(static_cast<Eigen::Index>(k)) = from.col(static_cast<Eigen::Index>(order[at + k]));
  return out;
}

// The fraction of logits on the right side of 0 (expert: above).
double accuracy(const Eigen::MatrixXd& z, bool expert) {
  if (z.cols() == 0) return 0.0;
  Eigen::Index right = 0;
  for (Eigen::Index s = 0; s < z.cols(); ++s) right += (z(0, s) > 0.0) == expert ? 1 : 0;
  return static_cast<double>(right) / static_cast<double>(z.cols());
}

}  // namespace

Eigen::MatrixXd released_interpolation_rows(const ExpertTrajectories& expert, double speed_scale_mps) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < expert.points.size(); ++k) {
    groups[{expert.points[k].ordinal, expert.points[k].drivable}].push_back(k);
  }
  std::vector<Eigen::VectorXd> rows;
  for (auto& [key, members] : groups) {
    std::stable_sort(members.begin(), members.end(),
                     [&](std::size_t a, std::size_t b) { return expert.points[a].time_ms < expert.points[b].time_ms; });
    for (const std::size_t k : members) {
      const Eigen::VectorXd x = point_column(expert.points[k], speed_scale_mps);
      Eigen::VectorXd row(2 * kPoint + 1);
      row << x, x, 0.0;
      rows.push_back(row);
    }
    const Eigen::VectorXd first = point_column(expert.points[members.front()], speed_scale_mps);
    const Eigen::VectorXd last = point_column(expert.points[members.back()], speed_scale_mps);
    for (std::size_t j = 1; j < members.size(); ++j) {
      const double dt =
          static_cast<double>(expert.points[members[j]].time_ms - expert.points[members[j - 1]].time_ms) / 1000.0;
      Eigen::VectorXd row(2 * kPoint + 1);
      row << first, last, dt;
      rows.push_back(row);
    }
  }
  Eigen::MatrixXd out(2 * kPoint + 1, static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = rows[k];
  return out;
}

Eigen::MatrixXd generated_interpolation_rows(const Eigen::MatrixXd& inputs) {
  Eigen::MatrixXd out(2 * inputs.rows() + 1, inputs.cols());
  out.topRows(inputs.rows()) = inputs;
  out.middleRows(inputs.rows(), inputs.rows()) = inputs;
  out.bottomRows(1).setZero();
  return out;
}

ReconstructionDiscriminator initial_reconstruction_discriminator(std::uint32_t rows, std::uint32_t hidden,
                                                                 std::uint64_t seed) {
  return {initial_trainable_mlp({rows, hidden, hidden, rows}, nn::Activation::tanh, seed, streams::kReconstructionInit),
          initial_trainable_mlp({rows, hidden, hidden, 1}, nn::Activation::tanh, seed,
                                streams::kReconstructionDiscriminatorInit)};
}

Eigen::MatrixXd reconstruction_logits(const ReconstructionDiscriminator& net, const Eigen::MatrixXd& x) {
  MlpCache r, d;
  const Eigen::MatrixXd& reconstructed = net.reconstruction.forward(x, &r);
  return net.discriminator.forward(reconstructed, &d);
}

double reconstruction_discriminator_loss(const ReconstructionDiscriminator& net, const Eigen::MatrixXd& generated,
                                         const Eigen::MatrixXd& expert, Eigen::VectorXd* d_reconstruction,
                                         Eigen::VectorXd* d_discriminator) {
  const bool gradients = d_reconstruction != nullptr && d_discriminator != nullptr;
  // Both classes in one pass: the generated columns first.
  Eigen::MatrixXd x(generated.rows(), generated.cols() + expert.cols());
  x.leftCols(generated.cols()) = generated;
  x.rightCols(expert.cols()) = expert;
  MlpCache r_cache, d_cache;
  const Eigen::MatrixXd reconstructed = net.reconstruction.forward(x, &r_cache);
  const Eigen::MatrixXd& z = net.discriminator.forward(reconstructed, &d_cache);
  const auto ng = static_cast<double>(std::max<Eigen::Index>(generated.cols(), 1));
  const auto ne = static_cast<double>(std::max<Eigen::Index>(expert.cols(), 1));
  const auto entries = ng * static_cast<double>(generated.rows());
  double loss = 0.0;
  Eigen::MatrixXd d_z(1, gradients ? x.cols() : 0);
  for (Eigen::Index s = 0; s < x.cols(); ++s) {
    const bool is_expert = s >= generated.cols();
    // -log sigmoid(z) for the expert, -log sigmoid(-z) for the generated; d/dz = sigmoid(z) - label.
    loss += (is_expert ? elementary::softplus(-z(0, s)) : elementary::softplus(z(0, s))) / (is_expert ? ne : ng);
    if (gradients) d_z(0, s) = (elementary::sigmoid(z(0, s)) - (is_expert ? 1.0 : 0.0)) / (is_expert ? ne : ng);
  }
  const Eigen::MatrixXd error = reconstructed.leftCols(generated.cols()) - generated;
  loss += error.squaredNorm() / entries;
  if (!gradients) return loss;
  Eigen::MatrixXd d_reconstructed = net.discriminator.backward_to_input(d_cache, d_z, d_discriminator);
  d_reconstructed.leftCols(generated.cols()) += (2.0 / entries) * error;
  net.reconstruction.backward(r_cache, d_reconstructed, d_reconstruction);
  return loss;
}

DiscriminatorReport train_reconstruction_discriminator(ReconstructionDiscriminator& net, Adam& reconstruction_adam,
                                                       Adam& discriminator_adam, const Eigen::MatrixXd& expert,
                                                       const Eigen::MatrixXd& generated, int steps, int minibatch,
                                                       kernel::random::RandomStream& shuffle) {
  DiscriminatorReport report;
  const auto n_g = static_cast<std::size_t>(generated.cols()), n_e = static_cast<std::size_t>(expert.cols());
  if (n_g > 0 && n_e > 0 && steps > 0) {
    std::vector<std::size_t> g_order = identity_order(n_g), e_order = identity_order(n_e);
    std::size_t g_at = n_g, e_at = n_e;
    const auto size = static_cast<std::size_t>(std::max(minibatch, 1));
    Eigen::VectorXd d_r(static_cast<Eigen::Index>(net.reconstruction.parameter_count()));
    Eigen::VectorXd d_d(static_cast<Eigen::Index>(net.discriminator.parameter_count()));
    for (int step = 0; step < steps; ++step) {
      if (g_at == n_g) shuffle_in_place(g_order, shuffle), g_at = 0;
      const std::size_t m = std::min(size, n_g - g_at);
      const Eigen::MatrixXd g = columns(generated, g_order, g_at, m);
      g_at += m;
      Eigen::MatrixXd e(expert.rows(), static_cast<Eigen::Index>(std::min(m, n_e)));
      for (Eigen::Index k = 0; k < e.cols(); ++k) {
        if (e_at == n_e) shuffle_in_place(e_order, shuffle), e_at = 0;
        e.col(k) = expert.col(static_cast<Eigen::Index>(e_order[e_at++]));
      }
      d_r.setZero();
      d_d.setZero();
      reconstruction_discriminator_loss(net, g, e, &d_r, &d_d);
      reconstruction_adam.step(net.reconstruction.parameters(), d_r);
      discriminator_adam.step(net.discriminator.parameters(), d_d);
      ++report.steps;
    }
  }
  report.loss = reconstruction_discriminator_loss(net, generated, expert, nullptr, nullptr);
  report.expert_accuracy = accuracy(reconstruction_logits(net, expert), true);
  report.generated_accuracy = accuracy(reconstruction_logits(net, generated), false);
  return report;
}

}  // namespace learner
