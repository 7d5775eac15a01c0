// prior_unit: what prior_scale measures (docs/method.md §4).

#include <gtest/gtest.h>

#include <cmath>

#include "hdrl/agents/agent_support.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"

namespace hdrl {
namespace {

constexpr int kObservationSize = 4;

// A zero model with priors only, so that its Q-values are the priors' Q_P(s, a).
Config prior_only(int dim, PriorUnit unit) {
  Config config = preset_for("bqhd");
  config.dim = dim;
  config.ensemble_size = 8;
  config.model_init = ModelInit::zero;
  config.prior_scale = 2.0;
  config.prior_unit = unit;
  config.replay_capacity = 64;
  return config;
}

// States several encoder bandwidths wide, so that their phases cover the circle.
RowMatrix random_states(int count) {
  Pcg64 rng(7);
  RowMatrix states(count, kObservationSize);
  for (Eigen::Index i = 0; i < states.size(); ++i) {
    states.data()[i] = static_cast<float>(3.0 * rng.normal());
  }
  return states;
}

// The sample standard deviation of each sub-model's Q_P over the states, pooled over sub-models.
double prior_q_spread(const HdcAgent& agent, const RowMatrix& states) {
  RowMatrix features;
  agent.encoder().encode(states, features);
  RowMatrix q;
  agent.ensemble().q_values(features, q);  // states x sub-models: one action
  const Eigen::MatrixXd centred = q.cast<double>().rowwise() - q.cast<double>().colwise().mean();
  const double pooled_variance =
      centred.squaredNorm() / (static_cast<double>(q.cols()) * static_cast<double>(q.rows() - 1));
  return std::sqrt(pooled_variance);
}

TEST(PriorUnit, QGivesThePriorQValueASpreadOfPriorScaleOverStatesAtEveryDimension) {
  const RowMatrix states = random_states(4000);
  for (const int dim : {500, 2000, 8000}) {
    const HdcAgent agent(prior_only(dim, PriorUnit::q), kObservationSize, 1, 3);
    EXPECT_NEAR(prior_q_spread(agent, states), 2.0, 0.05 * 2.0) << "D = " << dim;
  }
}

TEST(PriorUnit, ElementShrinksThePriorQValueSpreadAsTheDimensionGrows) {
  const RowMatrix states = random_states(4000);
  const HdcAgent agent(prior_only(2000, PriorUnit::element), kObservationSize, 1, 3);
  const double spread = 2.0 / std::sqrt(2.0 * 2000);
  EXPECT_NEAR(prior_q_spread(agent, states), spread, 0.05 * spread);
}

TEST(PriorUnit, ElementDrawsThePriorAsEachElementsStandardDeviationLikeTheEnsembleItself) {
  const Config config = prior_only(500, PriorUnit::element);
  const HdcAgent agent(config, kObservationSize, 2, 3);
  Pcg64 rng = Pcg64::for_stream(3, kInitStream);
  const PhasorEncoder encoder(kObservationSize, config.dim, config.bias_phase, config.obs_scale,
                              rng);
  const StackedEnsemble direct(config.ensemble_size, 2, config.dim, config.model_init,
                               config.prior_scale, rng);
  EXPECT_EQ(agent.ensemble().prior(), direct.prior());
  EXPECT_EQ(agent.encoder().theta(), encoder.theta());
}

TEST(PriorUnit, QIsTheDefault) {
  Config keyed = preset_for("bqhd");
  set_key(keyed, "prior_unit", "q");
  EXPECT_EQ(keyed, preset_for("bqhd"));
}

TEST(PriorUnit, QScalesTheSameDrawBySqrtTwoD) {
  const HdcAgent element(prior_only(500, PriorUnit::element), kObservationSize, 2, 3);
  const HdcAgent q(prior_only(500, PriorUnit::q), kObservationSize, 2, 3);
  const RowMatrix scaled = element.ensemble().prior() * static_cast<float>(std::sqrt(1000.0));
  EXPECT_TRUE(q.ensemble().prior().isApprox(scaled, 1e-6F));
}

}  // namespace
}  // namespace hdrl
