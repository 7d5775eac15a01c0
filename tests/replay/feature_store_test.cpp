#include "hdrl/replay/feature_store.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/error_of.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Features of state `i` of width 3, told apart from every other state's.
Eigen::RowVectorXf features(float i) { return Eigen::RowVector3f(i, i + 0.25F, -i); }

TEST(FeatureStore, GathersTheStatesFeaturesThenTheNextStatesFeaturesOfTheNextSlots) {
  FeatureStore store(4, 3);
  for (int slot = 0; slot < 3; ++slot) {
    store.put(slot, features(static_cast<float>(slot)), features(10.0F + static_cast<float>(slot)));
  }
  const std::vector<int> slots{2, 0, 2};
  const std::vector<int> next_slots{2, 1, 0};
  RowMatrix out;
  store.gather(slots, next_slots, out);
  ASSERT_EQ(out.rows(), 6);
  ASSERT_EQ(out.cols(), 3);
  for (std::size_t b = 0; b < slots.size(); ++b) {
    EXPECT_EQ(out.row(static_cast<Eigen::Index>(b)), features(static_cast<float>(slots[b])))
        << "row " << b;
    EXPECT_EQ(out.row(static_cast<Eigen::Index>(b + slots.size())),
              features(10.0F + static_cast<float>(next_slots[b])))
        << "row " << b + slots.size();
  }
}

// What gathering from a store of four slots, slot 0 filled, throws.
std::string gather_error(const std::vector<int>& slots, const std::vector<int>& next_slots) {
  FeatureStore store(4, 3);
  store.put(0, features(0.0F), features(0.0F));
  RowMatrix out;
  return testing::error_of([&] { store.gather(slots, next_slots, out); });
}

TEST(FeatureStore, RejectsNextSlotsThatAreNotOnePerSlot) {
  EXPECT_THAT(gather_error({0, 0}, {0}), HasSubstr("gathers 2 states but 1 next states"));
}

TEST(FeatureStore, PuttingAFilledSlotAgainReplacesIt) {
  FeatureStore store(2, 3);
  store.put(0, features(1.0F), features(2.0F));
  store.put(1, features(3.0F), features(4.0F));
  store.put(0, features(5.0F), features(6.0F));  // the buffer wrapped around
  RowMatrix out;
  store.gather(std::vector<int>{0, 1}, std::vector<int>{0, 1}, out);
  EXPECT_EQ(out.row(0), features(5.0F));
  EXPECT_EQ(out.row(1), features(3.0F));
  EXPECT_EQ(out.row(2), features(6.0F));
  EXPECT_EQ(out.row(3), features(4.0F));
}

TEST(FeatureStore, RejectsSizesThatAreNotPositive) {
  EXPECT_THAT([] { FeatureStore(0, 3); },
              ThrowsMessage<Error>(HasSubstr("positive sizes, got capacity 0, width 3")));
  EXPECT_THROW(FeatureStore(3, 0), Error);
  EXPECT_THROW(FeatureStore(-2, 3), Error);
}

TEST(FeatureStore, RejectsASlotAheadOfTheFilledOnes) {
  FeatureStore store(4, 3);
  store.put(0, features(0.0F), features(0.0F));
  EXPECT_THAT([&] { store.put(2, features(0.0F), features(0.0F)); },
              ThrowsMessage<Error>(HasSubstr("(1 filled, width 3) cannot put slot 2")));
  EXPECT_THROW(store.put(-1, features(0.0F), features(0.0F)), Error);
}

TEST(FeatureStore, RejectsASlotBeyondItsCapacity) {
  FeatureStore store(1, 3);
  store.put(0, features(0.0F), features(0.0F));
  EXPECT_THROW(store.put(1, features(0.0F), features(0.0F)), Error);
}

TEST(FeatureStore, RejectsFeaturesOfAnotherWidth) {
  FeatureStore store(2, 3);
  EXPECT_THAT([&] { store.put(0, Eigen::RowVector2f(1, 2), features(0.0F)); },
              ThrowsMessage<Error>(HasSubstr("of widths 2 and 3")));
  EXPECT_THROW(store.put(0, features(0.0F), Eigen::RowVector4f(1, 2, 3, 4)), Error);
}

TEST(FeatureStore, RejectsGatheringASlotNotYetFilled) {
  EXPECT_THAT(gather_error({0, 1}, {0, 0}), HasSubstr("holds 1 slots, asked for slot 1"));
  EXPECT_THAT(gather_error({0, 0}, {0, 1}), HasSubstr("holds 1 slots, asked for slot 1"));
}

}  // namespace
}  // namespace hdrl
