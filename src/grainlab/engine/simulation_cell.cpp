// The Simulation's periodic cell: its loading (strain rates or stress servos), the
// strain rate of one axis, and the work the cell's deformation does on the sample.
#include <fmt/format.h>


#include "grainlab/core/errors.hpp"
#include "grainlab/engine/cell_deformation.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

void Simulation::book_cell_work(const Vec3& stretch) {
    // Paper 002 eqs 5 and 12: dW = V sigma : d(eps), the stress at the middle of the step
    // (mean of its two ends) and the affine strain increment the contacts felt, 1 - stretch.
    double work = 0.0, mean_stress_sum = 0.0, volumetric_increment = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double mid = 0.5 * (previous_stress_sum_[4 * a] + tally_.stress_sum[4 * a]);
        const double increment = 1.0 - stretch[a];  // compression positive
        work += mid * increment;
        mean_stress_sum += mid / 3.0;
        volumetric_increment += increment;
    }
    // Shear: the affine motion L_ab l_b dt of a contact's branch works against f_a, so the
    // entry S_ab = sum f_a l_b (row a, column b) pairs with L_ab; compression positive,
    // dW = -S_ab L_ab dt. It is deviatoric (trace free) and goes to W_distortional.
    if (velocity_gradient_.has_shear()) {
        constexpr int entry[3] = {1, 2, 5};  // xy, xz, yz in the row-major 3x3 sum
        for (int k = 0; k < 3; ++k) {
            const double mid =
                0.5 * (previous_stress_sum_[entry[k]] + tally_.stress_sum[entry[k]]);
            work -= mid * velocity_gradient_.shear[k] * settings_.time_step;
        }
    }
    ledger_.W_boundary += work;
    work_split_.W_volumetric += mean_stress_sum * volumetric_increment;   // eq 7, eq 14
    work_split_.W_distortional += work - mean_stress_sum * volumetric_increment;  // eq 6, 13
    previous_stress_sum_ = tally_.stress_sum;
}

void Simulation::set_cell_loading(const boundary::CellLoading& loading) {
    for (int a = 0; a < 3; ++a) {
        const auto& axis = loading.axes[a];
        if (axis.mode == boundary::AxisControl::fixed) continue;
        if (!box_ || !box_->periodic[a])
            throw InputError(fmt::format(
                "axis {} of the cell is loaded but the sample has no periodic box along it",
                "xyz"[a]));
        if (axis.mode == boundary::AxisControl::stress && !(axis.target_stress > 0.0))
            throw InputError(fmt::format(
                "target stress along {} must be positive (compression), found {} Pa", "xyz"[a],
                axis.target_stress));
    }
    for (int k = 0; k < 3; ++k) {
        const boundary::ShearPlane& plane = boundary::shear_planes[k];
        if (loading.shear_rate[k] == 0.0) continue;
        if (!box_ || !box_->periodic[plane.first_axis] || !box_->periodic[plane.second_axis])
            throw InputError(fmt::format(
                "shear {} of the cell needs a periodic box along both {} and {}", plane.name,
                "xyz"[plane.first_axis], "xyz"[plane.second_axis]));
    }
    if (!(loading.servo_relaxation > 0.0 && loading.servo_relaxation <= 1.0))
        throw InputError(fmt::format("servo relaxation must be in (0, 1], found {}",
                                     loading.servo_relaxation));
    if (!(loading.max_strain_rate > 0.0))
        throw InputError(fmt::format("maximum strain rate must be positive, found {} 1/s",
                                     loading.max_strain_rate));
    cell_loading_ = loading;
    velocity_gradient_ = {};
    // The cell work needs the stress of the step before the first deformed one.
    if (!tally_has_stress_) {
        compute_forces(0.0, true);
        finish_observation();
    }
    previous_stress_sum_ = tally_.stress_sum;
}

void Simulation::set_cell_axis_strain_rate(int axis, double rate) {
    boundary::AxisLoading& a = cell_loading_.axes.at(axis);
    if (a.mode != boundary::AxisControl::strain_rate)
        throw InputError(fmt::format("axis {} of the cell is not strain-rate controlled", "xyz"[axis]));
    a.strain_rate = rate;
}

}  // namespace grainlab::engine
