#include "grainlab/prep/grain_scale.hpp"

#include <cmath>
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
        const double r = p.radius[i];
        // An ellipse's size is its equal-area diameter 2 sqrt(a b).
        diameters[i] = p.ellipses() ? 2.0 * std::sqrt(r * p.semi_minor[i]) : 2.0 * r;
        const double volume = p.ellipses()
                                  ? ParticleStore::ellipse_mass(1.0, r, p.semi_minor[i])
                                  : ParticleStore::body_mass(1.0, r, p.discs);  // unit density
        mass += p.mass(i);
        mass_density += p.mass(i) * (p.mass(i) / volume);
    }
    s.d50 = grading_statistics(diameters).sizes.d50;
    s.density = mass > 0.0 ? mass_density / mass : 0.0;
    return s;
}

}  // namespace grainlab::prep
