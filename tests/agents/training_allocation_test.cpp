// A training step of the HDC agents allocates nothing: acting, storing and the minibatch update
// run in buffers sized at the first steps. Counted by interposing the C allocator (which
// operator new and Eigen both end in) in this test program alone. A sanitizer brings its own
// allocator, so a sanitized build neither interposes nor counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "../support/test_names.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/run/task_defaults.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountsAllocations = false;
#else
constexpr bool kCountsAllocations = true;

namespace {
void count_one() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  count_one();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  count_one();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  count_one();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_one();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) {
  count_one();
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? 12 /* ENOMEM */ : 0;
}
}
#endif

namespace hdrl {
namespace {

constexpr int kEpisodeLength = 100;

// Observations of one environment's shape, each of the encoder's paths: CartPole's 4 entries
// (the fused product), LunarLander's 8 (the blocked product), Chain-100's thermometer and
// DeepSea-20's one-hot of 400 cells. Each differs from step to step.
struct ObservationKind {
  std::string env;
  int size;
  std::vector<float> (*at)(int t);
};

const ObservationKind kObservationKinds[] = {
    {"CartPole-v1", 4,
     [](int t) {
       const auto x = static_cast<float>(t % 37) * 0.01F;
       return std::vector<float>{x, -x, 0.5F * x, 0.05F - x};
     }},
    {"LunarLander-v3", 8,
     [](int t) {
       const auto x = static_cast<float>(t % 41) * 0.02F;
       return std::vector<float>{x, 1.0F - x, -0.3F * x, 0.1F + x, 0.5F * x, -x, 1.0F, 0.0F};
     }},
    {"Chain-100", 100,
     [](int t) {
       std::vector<float> thermometer(100, 0.0F);
       std::fill_n(thermometer.begin(), 1 + t % 100, 1.0F);
       return thermometer;
     }},
    {"DeepSea-20", 400,
     [](int t) {
       std::vector<float> one_hot(400, 0.0F);
       one_hot[static_cast<std::size_t>((7 * t) % 400)] = 1.0F;
       return one_hot;
     }},
};

void PrintTo(const ObservationKind& kind, std::ostream* out) { *out << kind.env; }

std::vector<std::vector<float>> observations(const ObservationKind& kind, int count) {
  std::vector<std::vector<float>> made;
  for (int t = 0; t < count; ++t) made.push_back(kind.at(t));
  return made;
}

// Steps of act and observe, with an episode boundary every kEpisodeLength steps.
void run_steps(HdcAgent& agent, const std::vector<std::vector<float>>& states, int first,
               int count) {
  for (int t = first; t < first + count; ++t) {
    if (t % kEpisodeLength == 0) agent.on_episode_start();
    const auto& state = states[static_cast<std::size_t>(t)];
    const auto& next = states[static_cast<std::size_t>(t + 1)];
    const bool episode_ends = (t + 1) % kEpisodeLength == 0;
    agent.observe({state, agent.act(state), 1.0, next, episode_ends, false});
    if (episode_ends) agent.on_episode_end();
  }
}

class TrainingAllocations
    : public ::testing::TestWithParam<std::tuple<std::string, ObservationKind>> {};

TEST_P(TrainingAllocations, AThousandTrainingStepsAllocateNothing) {
  if (!kCountsAllocations) GTEST_SKIP() << "a sanitizer's allocator is not interposed";
  const auto& [algo, kind] = GetParam();
  Config config = preset_for(algo);
  apply_task_defaults(config, kind.env, algo);
  HdcAgent agent(config, kind.size, 2, 0);
  // Past every task's warm-up (Chain's BQHD: 20 episodes of 100 steps here) by 1000 steps, so that
  // the replay buffer and every scratch reach their sizes.
  constexpr int kWarmUp = 3000;
  constexpr int kCounted = 1000;
  const auto states = observations(kind, kWarmUp + kCounted + 1);
  run_steps(agent, states, 0, kWarmUp);

  allocations = 0;
  counting = true;
  run_steps(agent, states, kWarmUp, kCounted);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(HdcAlgorithms, TrainingAllocations,
                         ::testing::Combine(::testing::Values("qhd", "tqhd", "bqhd"),
                                            ::testing::ValuesIn(kObservationKinds)),
                         [](const auto& param_info) {
                           return testing::camel_case(std::get<0>(param_info.param) + " on " +
                                                      std::get<1>(param_info.param).env);
                         });

}  // namespace
}  // namespace hdrl
