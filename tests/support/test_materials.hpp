#pragma once
// Materials of the verification tests: a grain described by the few constants a test
// varies, and the frictionless wall material of paper 000.
#include <vector>

#include "grainlab/contact/material.hpp"

namespace grainlab::testing {

struct GrainSpec {
    double shear_modulus = 29e9;  // Pa; tests often use 1 GPa to keep runs short
    double friction = 0.3;
    double normal_stiffness = 2e5;  // N/m, linear law
    double shear_stiffness = 1.5e5;
};

inline contact::Material grain(const GrainSpec& s) {
    contact::Material m;
    m.density = 2650.0;
    m.shear_modulus = s.shear_modulus;
    m.poisson_ratio = 0.2;
    m.friction = s.friction;
    m.normal_stiffness = s.normal_stiffness;
    m.shear_stiffness = s.shear_stiffness;
    return m;
}

// The grain and, at index 1, a frictionless wall of the same elasticity (paper 000).
inline std::vector<contact::Material> grain_and_frictionless_wall(const GrainSpec& s) {
    contact::Material wall = grain(s);
    wall.name = "wall";
    wall.friction = 0.0;
    return {grain(s), wall};
}

}  // namespace grainlab::testing
