#pragma once
// Runs a parameterised test for both contact laws, named after them.
#include <gtest/gtest.h>

#include "grainlab/contact/contact_model.hpp"

namespace grainlab::testing {

inline const auto both_laws =
    ::testing::Values(contact::LawKind::hertz_mindlin, contact::LawKind::linear);

struct LawName {
    std::string operator()(const ::testing::TestParamInfo<contact::LawKind>& info) const {
        return info.param == contact::LawKind::linear ? "linear" : "hertz_mindlin";
    }
};

}  // namespace grainlab::testing
