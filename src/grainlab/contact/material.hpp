#pragma once
// Material parameters (the "species" of a body), kept apart from per-contact state.
#include <string>

namespace grainlab::contact {

struct Material {
    std::string name = "default";
    double density = 2650.0;        // kg/m3 (not used for walls)
    double shear_modulus = 29e9;    // Pa, Hertz-Mindlin
    double poisson_ratio = 0.2;     // -, Hertz-Mindlin, in (-1, 0.5)
    double normal_stiffness = 1e6;  // N/m, linear law, stiffness of one body (PFC convention)
    double shear_stiffness = 1e6;   // N/m, linear law, stiffness of one body
    double friction = 0.5;          // Coulomb coefficient mu >= 0
    double restitution = 1.0;       // coefficient of restitution in (0, 1]; 1 = no contact damping

    double young_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

}  // namespace grainlab::contact
