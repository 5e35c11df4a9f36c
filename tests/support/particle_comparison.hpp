#pragma once
// Bit-for-bit comparison of two particle stores' dynamic state, for the tests that show a
// setting (thread count, pool block length) leaves every number unchanged.
#include <gtest/gtest.h>

#include "grainlab/core/particles.hpp"

namespace grainlab::testing {

inline void expect_identical_particles(const ParticleStore& a, const ParticleStore& b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.torque, b.torque);
}

}  // namespace grainlab::testing
