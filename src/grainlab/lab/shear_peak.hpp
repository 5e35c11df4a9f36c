#pragma once
// The peak of a shearing stage as far as it has run: the observed step of the largest
// eta = q / p' and the rose diagrams of that state (lab/shear_micromechanics.hpp). It is part
// of an interrupted test's progress (lab/stage_progress.hpp), since the roses of a past state
// cannot be recomputed when the test resumes.
#include <array>

#include "grainlab/analysis/rose_diagram.hpp"

namespace grainlab::lab {

struct ShearPeak {
    double stress_ratio = 0.0;  // eta at the peak
    long long step = 0;         // global step of the peak
    std::array<analysis::RoseDiagram, 3> roses{};  // x-y, x-z, y-z
};

}  // namespace grainlab::lab
