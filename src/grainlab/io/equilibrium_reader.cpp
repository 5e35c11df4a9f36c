#include "grainlab/io/equilibrium_reader.hpp"

namespace grainlab::io {

void read_equilibrium_criteria(TableReader& t, EquilibriumCriteria& c) {
    namespace dim = dimension;
    c.stress_tolerance =
        t.quantity_or("stress_tolerance", dim::none, c.stress_tolerance, Bounds::positive());
    c.isotropy_tolerance =
        t.quantity_or("isotropy_tolerance", dim::none, c.isotropy_tolerance, Bounds::positive());
    c.unbalanced_force_ratio = t.quantity_or("unbalanced_force_ratio", dim::none,
                                             c.unbalanced_force_ratio, Bounds::positive());
    c.kinetic_ratio = t.quantity_or("kinetic_ratio", dim::none, c.kinetic_ratio, Bounds::positive());
}

}  // namespace grainlab::io
