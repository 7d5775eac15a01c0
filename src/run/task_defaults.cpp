#include "hdrl/run/task_defaults.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <string>

#include "hdrl/envs/registry.hpp"

namespace hdrl {
namespace {

// obs_scale is the phasor encoder's setting: the DQNs see the observations as they are.
constexpr AlgorithmFamily kEncoderAlgorithms = AlgorithmFamily::hdc;
// The prior is the ensembles' alone.
const std::vector<std::string_view> kEnsembles{"tqhd", "bqhd"};
// Chain's kernel width, warm-up and discount were tuned for BQHD; the others keep those their rows
// ran with.
const std::vector<std::string_view> kBqhd{"bqhd"};
const std::vector<std::string_view> kQhdAndTqhd{"qhd", "tqhd"};

// The encoder's bandwidth: with Theta ~ N(0, 1) two encodings are about exp(-|s - s'|^2 / 2)
// alike, so each observation is scaled until its typical range spans a few radians of phase.
const TaskDefault kCartPoleScale{
    "obs_scale=2,2,20,3",
    "the pole angle ends the episode at +-0.21 rad, invisible to a kernel one unit wide; BQHD went "
    "from 267 to the 2000-step cap with it (docs/REPRODUCTION.md, tuning log)",
    kEncoderAlgorithms};
// With Eq. 5's 1/D a prior N(0, sigma^2) spreads each Q-value by sigma / sqrt(2D): 0.08 for the
// paper's sigma = 5 at D = 2000, too little to keep the sub-models apart on CartPole.
const TaskDefault kCartPolePriorUnit{
    "prior_unit=element",
    "the prior below was tuned per element, before prior_unit = q was the default", kEnsembles};
const TaskDefault kCartPolePrior{
    "prior_scale=150",
    "prior spread ~2.4 in Q units: BQHD 1999 on CartPole-long over 5 seeds, against 1511 with "
    "63 and 225 with 5 (docs/REPRODUCTION.md, tuning log)",
    kEnsembles};
// A cart that drifts at 0.2 m/s reaches the track's edge about 350 steps after it starts to
// drift: at 0.99 that loss weighs 0.99^350 = 3% in the Q-values, too little to stop in time.
const TaskDefault kCartPoleLongDiscount{
    "gamma=0.997",
    "runs at the 2000-step cap fell back as the cart drifted off the track, a loss 350 steps away "
    "that 0.99 weighs at 3% and 0.997 at 35%: every tuning seed at 2000 at episode 400, the "
    "slowest seed's cumulative return 462 629 against 321 603 (docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kAcrobotScale{
    "obs_scale=1,1,1,1,0.3,0.15",
    "the Python reference's BQHD reached Acrobot-sparse's goal in 83-98% of late episodes with it, "
    "never with the raw observations; ours scores 95 +- 11 (docs/REPRODUCTION.md, table2)",
    kEncoderAlgorithms};
// Acrobot-sparse wants a small prior: per element, 5 is 0.08 in Q units.
const TaskDefault kAcrobotPriorUnit{
    "prior_unit=element",
    "with the prior below, per element as table2 measured it, BQHD averaged 72 over episodes "
    "81-100 of Acrobot-sparse; 1, 5, 20 and 100 in Q units gave 39, 26, 11 and 6 "
    "(docs/REPRODUCTION.md, tuning log)",
    kEnsembles};
const TaskDefault kAcrobotPrior{"prior_scale=5", "table2's prior, the paper's sigma per element",
                                kEnsembles};
// Acrobot-sparse's BQHD swings up sooner with half the bandwidth, a smaller step and targets over
// three steps, chosen together by one tuning round; QHD and TQHD keep the rows they ran with.
const TaskDefault kAcrobotSparseScale{kAcrobotScale.assignment, kAcrobotScale.why, kQhdAndTqhd};
const TaskDefault kAcrobotSparseBqhdScale{
    "obs_scale=0.5,0.5,0.5,0.5,0.15,0.075",
    "with the step and n_step below, BQHD averaged 97 over episodes 81-100 of Acrobot-sparse on "
    "the tuning seeds and 97 held out, against 72 and 87 with QHD's and TQHD's 1,1,1,1,0.3,0.15, "
    "a step of 0.05 and one-step targets (docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kAcrobotSparseBqhdStep{
    "learning_rate=0.035", "chosen with the bandwidth above (docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kAcrobotSparseBqhdNStep{
    "n_step=3",
    "the goal's value travels back three steps per update: the 20-episode average reached 90 by a "
    "median episode of 25 on the tuning seeds and 22 held out, 42 with one-step targets at the "
    "same bandwidth and step (docs/REPRODUCTION.md, tuning log)",
    kBqhd};

// Chain's thermometer observation: at unit scale neighbouring states are only exp(-1/2) alike,
// so nothing learnt or assumed in one state carries to the next. One scale for every length.
const TaskDefault kChainScale{
    "obs_scale=0.05",
    "states d apart are exp(-d / 800) alike, so a prior leans the same way along the whole chain "
    "and what is learnt carries along it; 0.1 solved Chain-100 in none of three probes "
    "(docs/REPRODUCTION.md, tuning log); the chain experiment's QHD and TQHD rows ran with it",
    kQhdAndTqhd};
const TaskDefault kChainBqhdScale{
    "obs_scale=0.07",
    "states d apart are exp(-d / 408) alike: with the warm-up and discount below, Chain-100 in "
    "106.4 episodes on average against BDQN's 108.5 (0.05: 107.8), the largest smallest lead over "
    "BDQN's mean of the fourth round (docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kChainStep{
    "learning_rate=0.02",
    "with a kernel this wide a minibatch's 32 states are nearly one, and its summed increments "
    "move Q by about 32 x the rate times the error: 0.05 overshoots (docs/REPRODUCTION.md, "
    "tuning log)",
    kEncoderAlgorithms};
const TaskDefault kChainWarmUp{
    "learning_starts=700",
    "updates from the first minibatch cancelled the priors' optimism along the whole chain "
    "before a right-leaning sub-model had acted: seed 3 solved no length from 50 on without it; "
    "the chain experiment's QHD and TQHD rows ran with it (docs/REPRODUCTION.md, tuning log)",
    kQhdAndTqhd};
// BQHD's warm-up counts whole episodes, so that as many sub-models act on their priors alone
// before the first update at every length (700 steps are 37 episodes of Chain-10, 6 of
// Chain-100), and a longer discount slows the decay of the optimism the updates then cancel.
const TaskDefault kChainBqhdWarmUp{
    "learning_starts=20",
    "20 episodes acted by the priors alone: at 700 steps Chain-80 seed 0 never solved, as none of "
    "its right-leaning sub-models had acted before the updates began (docs/REPRODUCTION.md, "
    "tuning log)",
    kBqhd};
const TaskDefault kChainBqhdWarmUpUnit{"learning_starts_unit=episodes",
                                       "the warm-up above counts episodes", kBqhd};
const TaskDefault kChainBqhdDiscount{
    "gamma=0.999",
    "with the warm-up above, BQHD solved every tuning seed at every length, each sooner than "
    "BDQN's mean; with 0.99 Chain-100 took 122 episodes against BDQN's 108.5 "
    "(docs/REPRODUCTION.md, tuning log)",
    kBqhd};
// The +10 at the chain's end reaches its start only through N backups; a target over n steps
// carries it n states per update.
const TaskDefault kChainBqhdNStep{
    "n_step=20",
    "every tuning seed at every length solved by episode 59-65 on average (Chain-100: 64.4 against "
    "106.4 with one-step targets and BDQN's 108.5); held out 48 of 50 runs, against 47 "
    "(docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kChainPrior{
    "prior_scale=0.5",
    "a spread of 0.5 in Q units solved 5 of 5 tuning seeds at N = 10, 20, 50 and 100, by episode "
    "72, 62, 71 and 185 on average; with 1 (warm-up 1000) Chain-50 and 100 took 97 and 362, "
    "with 0.5 77 and 173 (docs/REPRODUCTION.md, tuning log)",
    kEnsembles};

// DeepSea's one-hot observation has no geometry for a kernel to share: at unit scale any two cells
// are exp(-1) alike, so what is learnt in one cell leaks into every other.
const TaskDefault kDeepSeaScale{
    "obs_scale=3",
    "two cells' encodings are exp(-9) alike, nearly a table: with the step below BQHD solved "
    "DeepSea-20 and 30 in 601 and 1246 episodes on average, against 1716 and 4445 at unit scale "
    "with the step at 0.05 (docs/REPRODUCTION.md, tuning log)",
    kEncoderAlgorithms};
const TaskDefault kDeepSeaStep{
    "learning_rate=0.5",
    "a nearly tabular model takes a large step stably: 0.2, 0.5 and 1 solved DeepSea-30 in 1813, "
    "1246 and 1247 episodes (docs/REPRODUCTION.md, tuning log)",
    kEncoderAlgorithms};
const TaskDefault kDeepSeaPrior{
    "prior_scale=2",
    "a spread of 2 in Q units, beside the treasure's 1: DeepSea-30 in 1121 episodes, against 1246 "
    "with 5 (docs/REPRODUCTION.md, tuning log)",
    kEnsembles};
const TaskDefault kDeepSeaEnsembleSize{
    "ensemble_size=20",
    "bsuite's size: DeepSea-20 and 30 in 517 and 1069 episodes against 595 and 1121 with 10, "
    "and the one tuning seed of DeepSea-40 that 10 sub-models never solved, in 2041 "
    "(docs/REPRODUCTION.md, tuning log)",
    kEnsembles};

// LunarLander-touchdown pays 0 until the touchdown's +100: a prior of 5 in Q units, beside what
// that reward is worth discounted over the 100-odd steps of a descent, keeps every sub-model
// flying its prior's policy, which touches down less often than random actions do.
const TaskDefault kTouchdownScale{
    "obs_scale=1.5",
    "with the prior below, a bandwidth of 2 gave BQHD's mean over episodes 301-400 33 on the "
    "tuning seeds and 19 held out with one-step targets, against 4.2 and 4.6 with raw "
    "observations and a prior of 5; with the targets and the step below, 1.5 gave 52 and 41, "
    "against 2's 51 and 37 (docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kTouchdownStep{
    "learning_rate=0.035",
    "chosen with the bandwidth above; either alone did worse on the tuning seeds (46 and 49) "
    "(docs/REPRODUCTION.md, tuning log)",
    kBqhd};
const TaskDefault kTouchdownPrior{
    "prior_scale=0.3",
    "a spread of 0.3 in Q units: 33 over episodes 301-400 of the tuning seeds, 29 with 0.1, and "
    "23 with 1 at raw scale (docs/REPRODUCTION.md, tuning log)",
    kBqhd};

// The touchdown's +100 comes a hundred-odd steps after the choices that earn it.
const TaskDefault kTouchdownNStep{
    "n_step=20",
    "targets over 20 steps carry the touchdown back 20 steps per update: BQHD's mean over "
    "episodes 301-400 was 51 on the tuning seeds and 37 held out, against 33 and 19 with one-step "
    "targets; 3, 6, 10, 15 and 30 steps gave 36, 30, 49, 34 and 34 (docs/REPRODUCTION.md, tuning "
    "log)",
    kBqhd};

const std::map<std::string_view, std::vector<TaskDefault>>& table() {
  static const std::map<std::string_view, std::vector<TaskDefault>> defaults{
      {"CartPole-v1", {kCartPoleScale, kCartPolePriorUnit, kCartPolePrior}},
      {"CartPole-long",
       {kCartPoleScale, kCartPolePriorUnit, kCartPolePrior, kCartPoleLongDiscount}},
      {"Acrobot-v1", {kAcrobotScale}},
      {"Acrobot-sparse",
       {kAcrobotSparseScale, kAcrobotSparseBqhdScale, kAcrobotPriorUnit, kAcrobotPrior,
        kAcrobotSparseBqhdStep, kAcrobotSparseBqhdNStep}},
      {"Chain-N",
       {kChainScale, kChainBqhdScale, kChainStep, kChainWarmUp, kChainBqhdWarmUp,
        kChainBqhdWarmUpUnit, kChainBqhdDiscount, kChainBqhdNStep, kChainPrior}},
      {"DeepSea-N", {kDeepSeaScale, kDeepSeaStep, kDeepSeaPrior, kDeepSeaEnsembleSize}},
      {"LunarLander-touchdown",
       {kTouchdownScale, kTouchdownStep, kTouchdownPrior, kTouchdownNStep}},
  };
  return defaults;
}

}  // namespace

bool TaskDefault::applies_to(const Algorithm& algorithm) const {
  if (const auto* family = std::get_if<AlgorithmFamily>(&algorithms)) {
    return algorithm.family == *family;
  }
  const auto& names = std::get<std::vector<std::string_view>>(algorithms);
  return std::ranges::find(names, algorithm.name) != names.end();
}

const std::vector<TaskDefault>& task_defaults(std::string_view env_name) {
  static const std::vector<TaskDefault> none;
  auto found = table().find(env_name);
  if (found == table().end()) found = table().find(registered_name(env_name));
  return found == table().end() ? none : found->second;
}

std::vector<TaskDefault> task_defaults_for(std::string_view env_name, std::string_view algorithm) {
  const Algorithm& entry_for = find_algorithm(algorithm);
  std::vector<TaskDefault> applying;
  std::copy_if(task_defaults(env_name).begin(), task_defaults(env_name).end(),
               std::back_inserter(applying),
               [&](const TaskDefault& entry) { return entry.applies_to(entry_for); });
  return applying;
}

void apply_task_defaults(Config& config, std::string_view env_name, std::string_view algorithm) {
  for (const auto& entry : task_defaults_for(env_name, algorithm)) {
    apply_assignment(config, entry.assignment);
  }
}

Config training_config(std::string_view algorithm, std::string_view env_name,
                       const std::filesystem::path& config_file,
                       std::span<const std::string> assignments) {
  Config config = preset_for(algorithm);
  apply_task_defaults(config, env_name, algorithm);
  if (!config_file.empty()) {
    apply_toml_file(config, config_file, {.selected = algorithm, .known = all_algorithms()});
  }
  for (const auto& assignment : assignments) apply_assignment(config, assignment);
  validate(config);
  return config;
}

}  // namespace hdrl
