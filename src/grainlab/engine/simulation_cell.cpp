// The Simulation's periodic cell: its loading (strain rates or stress servos), the
// strain rate of one axis, and the work the cell's deformation does on the sample.
#include <fmt/format.h>


#include "grainlab/core/errors.hpp"
#include "grainlab/engine/cell_deformation.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

void Simulation::book_cell_work() {
    // Paper 002 eqs 5 and 12: dW = V sigma : d(eps), by the trapezoidal rule over the step:
    // the stress sum at its start with the affine displacement written from the start
    // positions (L dt), and the one at its end with the same displacement written from the
    // end positions (L M^-1 dt, velocity_gradient.hpp), so that each contact's force is
    // paired with its own branch's displacement. Compression positive: dW = -S_ab G_ab dt,
    // S_ab = sum f_a l_b (row a, column b), paired with L_ab; the shear part is deviatoric
    // (trace free) and goes to W_distortional.
    const double dt = settings_.time_step;
    const boundary::VelocityGradient start = velocity_gradient_;
    const boundary::VelocityGradient end = velocity_gradient_.at_step_end(dt);
    auto half_work = [&](const std::array<double, 9>& stress_sum,
                         const boundary::VelocityGradient& gradient, double& mean_stress_work) {
        double work = 0.0, mean_stress = 0.0, volumetric = 0.0;
        for (int a = 0; a < 3; ++a) {
            work -= stress_sum[4 * a] * gradient.normal[a] * dt;
            mean_stress += stress_sum[4 * a] / 3.0;
            volumetric -= gradient.normal[a] * dt;
        }
        constexpr int entry[3] = {1, 2, 5};  // xy, xz, yz in the row-major 3x3 sum
        for (int k = 0; k < 3; ++k) work -= stress_sum[entry[k]] * gradient.shear[k] * dt;
        mean_stress_work += 0.5 * mean_stress * volumetric;  // eq 7, eq 14
        return 0.5 * work;
    };
    double volumetric_work = 0.0;
    const double work = half_work(previous_stress_sum_, start, volumetric_work) +
                        half_work(tally_.stress_sum, end, volumetric_work);
    ledger_.W_boundary += work;
    work_split_.W_volumetric += volumetric_work;
    work_split_.W_distortional += work - volumetric_work;  // eq 6, eq 13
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
