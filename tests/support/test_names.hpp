#pragma once

// Names for parameterised tests, so that CTest lists DqnAlgorithms/DqnDeterminism.X/Bdqn rather
// than a parameter's index. GoogleTest accepts letters, digits and underscores only.

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <string_view>

namespace hdrl::testing {

// Each run of letters and digits capitalised and joined: "cartpole-prior" -> "CartpolePrior",
// "mask_prob=1.5" -> "MaskProb1_5", "dim=-5" -> "DimMinus5". A minus sign and a decimal point
// are kept (as "Minus" and "_"), so that values which differ only by them get different names.
inline std::string camel_case(std::string_view text) {
  // <cctype> wants unsigned characters; 0 stands for "no character" before and after the text.
  auto at = [&](std::size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : static_cast<unsigned char>(0);
  };
  std::string name;
  bool word_start = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = at(i);
    if (std::isalnum(c)) {
      name += static_cast<char>(word_start ? std::toupper(c) : c);
      word_start = false;
      continue;
    }
    const unsigned char before = i > 0 ? at(i - 1) : 0;
    if (c == '-' && std::isdigit(at(i + 1)) && !std::isalnum(before)) name += "Minus";
    if (c == '.' && std::isdigit(at(i + 1)) && std::isdigit(before)) name += '_';
    word_start = true;
  }
  return name;
}

// For parameters that are names already (an algorithm, an experiment, a data file).
struct CamelCaseName {
  template <class Param>
  std::string operator()(const ::testing::TestParamInfo<Param>& info) const {
    return camel_case(info.param);
  }
};

// For cases that carry their own name, a `name` member.
struct NameMember {
  template <class Param>
  std::string operator()(const ::testing::TestParamInfo<Param>& info) const {
    return info.param.name;
  }
};

}  // namespace hdrl::testing
