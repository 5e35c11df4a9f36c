#pragma once
// The rule of the strain-rate servos (the periodic cell's axes and shear planes,
// boundary/cell_loading.hpp; the growth to a mean stress, lab/growth_stage.hpp): the rate
// that removes the share `relaxation` of the stress excess in one step, were the sample's
// response that of its present contacts at fixed centres (stiffness E, Pa per unit strain),
//   rate = relaxation (excess) / (E dt),  capped at |rate| <= cap.
// The contacts at fixed centres are the stiffest response the sample can have (rearranging
// only softens it), so a relaxation below 1 never overshoots the target in a static sample.
#include <algorithm>

namespace grainlab::boundary {

inline double servo_rate(double excess, double stiffness, double time_step, double relaxation,
                         double cap) {
    return std::clamp(relaxation * excess / (stiffness * time_step), -cap, cap);
}

}  // namespace grainlab::boundary
