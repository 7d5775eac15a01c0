// A training step of the HDC agents allocates nothing: acting, storing and the minibatch update
// run in buffers sized at the first steps. Counted by interposing the C allocator (which
// operator new and Eigen both end in) in this test program alone. A sanitizer brings its own
// allocator, so a sanitized build neither interposes nor counts.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <string>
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

constexpr int kObservationSize = 4;
constexpr int kEpisodeLength = 100;

// CartPole-shaped observations that differ from step to step, made before counting starts.
std::vector<std::vector<float>> observations(int count) {
  std::vector<std::vector<float>> made;
  for (int t = 0; t < count; ++t) {
    const auto x = static_cast<float>(t % 37) * 0.01F;
    made.push_back({x, -x, 0.5F * x, 0.05F - x});
  }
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

class TrainingAllocations : public ::testing::TestWithParam<std::string> {};

TEST_P(TrainingAllocations, AThousandTrainingStepsAllocateNothing) {
  if (!kCountsAllocations) GTEST_SKIP() << "a sanitizer's allocator is not interposed";
  Config config = preset_for(GetParam());
  apply_task_defaults(config, "CartPole-v1", GetParam());
  HdcAgent agent(config, kObservationSize, 2, 0);
  constexpr int kWarmUp = 2000;  // the replay buffer and every scratch reach their sizes
  constexpr int kCounted = 1000;
  const auto states = observations(kWarmUp + kCounted + 1);
  run_steps(agent, states, 0, kWarmUp);

  counting = true;
  run_steps(agent, states, kWarmUp, kCounted);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(HdcAlgorithms, TrainingAllocations,
                         ::testing::Values("qhd", "tqhd", "bqhd"), testing::CamelCaseName());

}  // namespace
}  // namespace hdrl
