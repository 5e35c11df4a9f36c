#pragma once
// The energy balance of one stage, from the cumulative ledger at its start and at its end.
// The ledger runs from the first stage on, so its energy_error is the run's cumulative error;
// a stage's own error is the change of energy_error over the stage, judged against the
// largest change of any ledger term over the stage (the boundary work of a test, the work
// of gravity in a settling, the kinetic energy of a gas), so that an error carried over from
// an earlier stage is not read as this stage's.
#include <algorithm>
#include <cmath>

#include "grainlab/energy/energy_ledger.hpp"

namespace grainlab::energy {

struct StageBalance {
    double error = 0.0;  // J, energy_error(end) - energy_error(start)
    double scale = 0.0;  // J, the largest |change| of a ledger term over the stage
    // error / scale, signed; 0 when nothing changed.
    double relative() const { return scale > 0.0 ? error / scale : 0.0; }
};

inline StageBalance stage_balance(const EnergyLedger& start, const EnergyLedger& end) {
    const auto a = start.values(), b = end.values();
    StageBalance s;
    for (std::size_t k = 0; k + 1 < a.size(); ++k)  // the last value is energy_error itself
        s.scale = std::max(s.scale, std::abs(b[k] - a[k]));
    s.error = end.error() - start.error();
    return s;
}

// energy_error relative to the largest ledger term: the run's cumulative balance (signed;
// 0 for an empty ledger).
inline double cumulative_relative_error(const EnergyLedger& ledger) {
    const double scale = ledger.largest_term();
    return scale > 0.0 ? ledger.error() / scale : 0.0;
}

}  // namespace grainlab::energy
