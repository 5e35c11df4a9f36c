#include "grainlab/lab/axial_test_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/axial_direction.hpp"
#include "grainlab/lab/isotropic_loading.hpp"

namespace grainlab::lab {
namespace {

bool holds_volume(io::Protocol p) {
    return p == io::Protocol::undrained_triaxial || p == io::Protocol::shear_probe;
}

}  // namespace

AxialTestControl::AxialTestControl(engine::Simulation& sim, const io::Stage& stage, Setup setup,
                                   double start_time)
    : start_time_(start_time) {
    const bool apply = setup == Setup::apply;
    const io::ProtocolLoading& l = *stage.loading;
    sense_ = l.extension ? -1.0 : 1.0;
    rate_ = sense_ * l.axial_strain_rate;
    target_inertia_number_ = l.target_inertia_number;
    max_rate_ = l.max_strain_rate;
    if (target_inertia_number_) grains_ = prep::grain_scale(sim.particles());
    max_platen_speed_ = l.max_platen_speed;
    lateral_follows_volume_ = holds_volume(stage.protocol);
    const bool drained = stage.protocol == io::Protocol::drained_triaxial;
    // An oedometer's lateral walls are held still: they need no servo to follow the test.
    const bool oedometer = stage.protocol == io::Protocol::oedometer;
    const bool planar = sim.dimension() == 2;
    axial_ = engine::axial_axis(planar);
    lateral_share_ = 1.0 / engine::lateral_axis_count(planar);

    if (fully_periodic_without_walls(sim)) {
        cell_ = true;
        if (!apply) return;
        boundary::CellLoading loading = stage.cell.value_or(boundary::CellLoading{});
        // The lateral servo must outrun the axial drive (the sample bulges at up to half the
        // axial rate, and more as it dilates) unless the stage sets its own cap.
        // An automatic rate grows as sqrt(p'): twice its value at the start bounds it for p'
        // up to four times the confining stress.
        const double fastest = target_inertia_number_ ? 2.0 * automatic_rate(sim) : l.axial_strain_rate;
        if (!stage.cell || loading.automatic_max_strain_rate)  // "auto": this rule too
            loading.max_strain_rate = std::max(boundary::CellLoading{}.max_strain_rate, 10.0 * fastest);
        loading.axes[axial_] = {boundary::AxisControl::strain_rate, rate_, 0.0};
        for (int a = 0; a < engine::lateral_axis_count(planar); ++a) {  // in 2D z is the thickness
            if (drained)
                loading.axes[a] = {boundary::AxisControl::stress, 0.0, l.confining};
            else if (lateral_follows_volume_)  // natural strains: eps_v = 0 exactly in rate
                loading.axes[a] = {boundary::AxisControl::strain_rate, -lateral_share_ * rate_, 0.0};
            else
                loading.axes[a] = {boundary::AxisControl::fixed, 0.0, 0.0};
        }
        sim.set_cell_loading(loading);
        return;
    }

    // The platen: the wall normal to the axis with a servo, else the upper one (normal -z, in
    // the plane -y).
    std::optional<WallRef> upper;
    for (std::size_t k = 0; k < sim.walls().size(); ++k) {
        const auto& w = sim.walls()[k];
        int sign = 0;
        const auto axis = engine::aligned_axis(w.normal, sign);
        if (!axis) continue;
        const WallRef ref{Kind::plane, k, *axis};
        if (*axis == axial_) {
            if (w.servo.active && !platen_) platen_ = ref;
            if (sign < 0) upper = ref;
        } else if (w.servo.active || oedometer) {
            lateral_.push_back(ref);
        }
    }
    for (std::size_t k = 0; k < sim.meshes().size(); ++k) {
        const auto& m = sim.meshes()[k];
        const auto face = m.aligned_face();
        if (!face) continue;
        const WallRef ref{Kind::mesh, k, face->axis};
        if (face->axis == axial_) {
            if (m.servo.active && !platen_) platen_ = ref;
            if (face->sign < 0) upper = ref;
        } else if (m.servo.active || oedometer) {
            lateral_.push_back(ref);
        }
    }
    for (std::size_t k = 0; k < sim.cylinders().size(); ++k)
        lateral_.push_back({Kind::cylinder, k, -1});
    if (!platen_) platen_ = upper;
    if (!platen_)
        throw InputError(planar ? "a 2D axial test needs a top plate: a wall normal to y, or a "
                                  "box periodic along x and y"
                                : "an axial test needs a platen: a plane wall (or box-face mesh) "
                                  "normal to z, or a periodic box on every axis");
    if (lateral_.empty())
        throw InputError(planar ? "a 2D axial test needs side walls that can follow the test: "
                                  "walls normal to x with a servo, or a box periodic along x "
                                  "and y"
                                : "an axial test needs lateral boundaries that can follow the "
                                  "test: plane walls (or box-face meshes) normal to x and y with "
                                  "a servo, or a cylinder wall, or a periodic box on every axis");

    auto servo_of = [&](const WallRef& w) -> boundary::WallServo& {
        switch (w.kind) {
            case Kind::plane: return sim.walls()[w.index].servo;
            case Kind::mesh: return sim.meshes()[w.index].servo;
            default: return sim.cylinders()[w.index].servo;
        }
    };
    if (apply) servo_of(*platen_).active = false;
    for (const WallRef& w : lateral_) {
        if (w.axis >= 0) ++lateral_per_axis_[w.axis];
        if (!apply) continue;
        boundary::WallServo& s = servo_of(w);
        if (drained) {
            s.active = true;
            s.target_stress = l.confining;
        } else {
            s.active = false;
            set_compression_speed(sim, w, 0.0);
        }
    }
    if (!apply) return;
    sim.validate_walls();
    before_step(sim);
}

void AxialTestControl::set_compression_speed(engine::Simulation& sim, const WallRef& w,
                                             double speed) const {
    switch (w.kind) {
        case Kind::plane: sim.walls()[w.index].set_compression_speed(speed); break;
        case Kind::mesh: sim.meshes()[w.index].set_compression_speed(speed); break;
        case Kind::cylinder: sim.cylinders()[w.index].set_compression_speed(speed); break;
    }
}

double AxialTestControl::automatic_rate(const engine::Simulation& sim) const {
    const auto& o = sim.observation();
    const double p = analysis::mean_stress(o.stress, o.planar);
    if (!(p > 0.0) || !(grains_.d50 > 0.0) || !(grains_.density > 0.0)) return 0.0;
    const double rate = *target_inertia_number_ * std::sqrt(p / grains_.density) / grains_.d50;
    return max_rate_ ? std::min(rate, *max_rate_) : rate;
}

double AxialTestControl::axial_rate(const engine::Simulation& sim) const {
    if (!target_inertia_number_) return rate_;
    const double rate = automatic_rate(sim);
    if (rate == 0.0) return 0.0;
    // Linear in time over the ramp: half the rate's strain, 2 auto_ramp_strain / rate long.
    const double ramp_time = 2.0 * auto_ramp_strain / rate;
    const double elapsed = sim.time() + sim.settings().time_step - start_time_;
    return sense_ * rate * std::min(1.0, elapsed / ramp_time);
}

void AxialTestControl::before_step(engine::Simulation& sim) const {
    const double rate = axial_rate(sim);
    if (cell_) {
        if (!target_inertia_number_) return;  // set once
        sim.set_cell_axis_strain_rate(axial_, rate);
        if (lateral_follows_volume_)
            for (int a = 0; a < axial_; ++a)  // the lateral axes come before the axial one
                sim.set_cell_axis_strain_rate(a, -lateral_share_ * rate);
        return;
    }
    const engine::SampleGeometry g = sim.geometry();
    const double height = g.extent[axial_].value_or(0.0);
    double platen = rate * height;  // a natural strain rate: dH/dt = -rate H
    if (max_platen_speed_) platen = std::clamp(platen, -*max_platen_speed_, *max_platen_speed_);
    set_compression_speed(sim, *platen_, platen);
    if (!lateral_follows_volume_) return;
    // Constant volume: the cross-section grows as the height shrinks, each lateral length
    // (or the radius) at half the axial rate (in the plane, the width at the axial rate),
    // shared between the moving walls of an axis.
    const double lateral_rate = height > 0.0 ? lateral_share_ * platen / height : 0.0;
    for (const WallRef& w : lateral_) {
        if (w.kind == Kind::cylinder) {
            set_compression_speed(sim, w, -lateral_rate * sim.cylinders()[w.index].radius);
            continue;
        }
        const double length = g.extent[w.axis].value_or(0.0);
        set_compression_speed(sim, w, -lateral_rate * length / lateral_per_axis_[w.axis]);
    }
}

}  // namespace grainlab::lab
