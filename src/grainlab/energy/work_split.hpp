#pragma once
// Volumetric and distortional parts of the boundary work (paper 002 eqs 6-7 and 13-14).
// Per step, with S = V sigma (midpoint of the step) and de the strain increment:
//   dW_v = (tr S / 3) de_v,    dW_d = S : de - dW_v,
// so W_v + W_d = W_boundary exactly; for axisymmetric states (sigma_x = sigma_y) dW_d is
// V q de_q of eq 6. These are parts of W_boundary, not extra terms of the balance.
namespace grainlab::energy {

struct WorkSplit {
    double W_volumetric = 0.0;
    double W_distortional = 0.0;
};

}  // namespace grainlab::energy
