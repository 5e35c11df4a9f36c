#include "grainlab/prep/grain_scale.hpp"

#include <numbers>
#include <vector>

#include "grainlab/prep/grading_statistics.hpp"

namespace grainlab::prep {

GrainScale grain_scale(const ParticleStore& p) {
    GrainScale s;
    if (p.size() == 0) return s;
    std::vector<double> diameters(p.size());
    double mass = 0.0, mass_density = 0.0;
    for (const std::size_t i : p.id_order()) {
        diameters[i] = 2.0 * p.radius[i];
        const double r = p.radius[i];
        const double volume = ParticleStore::body_mass(1.0, r, p.discs);  // of unit density
        mass += p.mass(i);
        mass_density += p.mass(i) * (p.mass(i) / volume);
    }
    s.d50 = grading_statistics(diameters).sizes.d50;
    s.density = mass > 0.0 ? mass_density / mass : 0.0;
    return s;
}

}  // namespace grainlab::prep
