#pragma once

// The config's choices as types: each is an enum from the moment a config key is read, so that
// no step of a run compares strings. Each has one table of names, the only place where its
// spelling in TOML, --set, --help and summary.json is written.

#include <span>
#include <string_view>

namespace hdrl {

// The initial model hypervectors: N(0, 1) entries or zeros.
enum class ModelInit { normal, zero };
// When the acting sub-model (or network) is re-drawn.
enum class Resample { step, episode };
// What target_sync and learning_starts count.
enum class CountUnit { steps, episodes };
// When a bootstrap mask is drawn: for every stored transition (the paper's optimisation, the
// default) or once per episode, shared by all of its transitions (the unoptimised original,
// docs/method.md §5).
enum class MaskDraw { per_transition, per_episode };
// What prior_scale measures: the spread of a sub-model's prior Q-value over states (q), or the
// standard deviation of each prior hypervector element, as the paper's text reads (element).
enum class PriorUnit { q, element };

template <class Choice>
struct ChoiceName {
  Choice value;
  std::string_view name;
};

inline constexpr ChoiceName<ModelInit> kModelInitNames[]{{ModelInit::normal, "normal"},
                                                         {ModelInit::zero, "zero"}};
inline constexpr ChoiceName<Resample> kResampleNames[]{{Resample::step, "step"},
                                                       {Resample::episode, "episode"}};
inline constexpr ChoiceName<CountUnit> kCountUnitNames[]{{CountUnit::steps, "steps"},
                                                         {CountUnit::episodes, "episodes"}};
inline constexpr ChoiceName<MaskDraw> kMaskDrawNames[]{{MaskDraw::per_transition, "step"},
                                                       {MaskDraw::per_episode, "episode"}};
inline constexpr ChoiceName<PriorUnit> kPriorUnitNames[]{{PriorUnit::q, "q"},
                                                         {PriorUnit::element, "element"}};

// Every value of a choice with its name, found by overload on the choice's type.
constexpr std::span<const ChoiceName<ModelInit>> choice_names(ModelInit) { return kModelInitNames; }
constexpr std::span<const ChoiceName<Resample>> choice_names(Resample) { return kResampleNames; }
constexpr std::span<const ChoiceName<CountUnit>> choice_names(CountUnit) { return kCountUnitNames; }
constexpr std::span<const ChoiceName<MaskDraw>> choice_names(MaskDraw) { return kMaskDrawNames; }
constexpr std::span<const ChoiceName<PriorUnit>> choice_names(PriorUnit) { return kPriorUnitNames; }

template <class Choice>
constexpr std::string_view name_of(Choice choice) {
  for (const auto& entry : choice_names(choice)) {
    if (entry.value == choice) return entry.name;
  }
  return {};
}

}  // namespace hdrl
