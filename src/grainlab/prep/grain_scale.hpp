#pragma once
// The grain scale of an inertia number I = strain_rate d50 sqrt(rho / p')
// (analysis/inertia_number.hpp): the median diameter of the grading by mass and the
// mass-weighted mean particle density, summed in id order (the storage order changes at every
// neighbour build, and a stage resumed mid-way must find the same values to the last bit).
#include "grainlab/core/particles.hpp"

namespace grainlab::prep {

struct GrainScale {
    double d50 = 0.0;       // m
    double density = 0.0;   // kg/m3
};

GrainScale grain_scale(const ParticleStore& particles);

}  // namespace grainlab::prep
