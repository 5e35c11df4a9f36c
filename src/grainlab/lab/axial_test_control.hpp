#pragma once
// The boundary control of an axial test along z (paper 000: a cube with servo walls; paper
// 001: a cylinder with platens and a radial servo wall; paper 002: a periodic cell), or in
// the plane along y (paper 003: a top plate and two servo side walls, or the plane's cell;
// engine/axial_direction.hpp):
//   drained triaxial   the lateral boundaries hold the confining stress (servo),
//   undrained          the lateral boundaries follow so that the volume stays constant,
//   oedometer          the lateral boundaries stay put (no lateral strain),
//   shear probe        as undrained (a constant-volume, purely deviatoric probe),
// while the axial strain is driven at a natural rate (compression, or extension): the
// stage's axial_strain_rate, or with axial_strain_rate = "auto" the rate whose inertia number
// is the target I (GDR MiDi 2004, analysis/inertia_number.hpp),
//   rate = I sqrt(p' / rho) / d50,
// with p' the mean stress of the last observed step (so it follows p' as the test goes on),
// d50 and rho the grading's (prep/grain_scale.hpp), capped at max_strain_rate, and ramped up
// linearly in time over the first auto_ramp_strain of axial strain (a step change of the
// platen speed would send a stress wave through the sample). A periodic cell's axes are
// set once and their rates updated before every step; walls get their velocities before
// every step from the sample's present extents, the platen capped at max_platen_speed.
#include <optional>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/prep/grain_scale.hpp"

namespace grainlab::lab {

// The axial strain over which an automatic rate ramps up from zero.
inline constexpr double auto_ramp_strain = 1e-4;

class AxialTestControl {
  public:
    // `apply`: sets servos and velocities (or the cell loading) for `stage`. `attach`: only
    // finds the boundaries, for a test resumed from a state saved while it ran (which holds
    // those settings, and the cell's present strain rates, which applying would reset).
    enum class Setup { apply, attach };

    // Throws InputError when the boundaries cannot run the test (no platen normal to z, no
    // lateral servo walls). `start_time`: when the test started (an automatic rate's ramp
    // counts from it).
    AxialTestControl(engine::Simulation& sim, const io::Stage& stage, Setup setup = Setup::apply,
                     double start_time = 0.0);

    // Wall velocities (or the cell's axis rates) for the coming step.
    void before_step(engine::Simulation& sim) const;

    // The natural axial strain rate for the coming step, compression positive.
    double axial_rate(const engine::Simulation& sim) const;

  private:
    enum class Kind { plane, cylinder, mesh };
    struct WallRef {
        Kind kind;
        std::size_t index;
        int axis;  // the wall's normal axis (the platen's the axial one); the cylinder's -1
    };

    void set_compression_speed(engine::Simulation& sim, const WallRef& w, double speed) const;
    // The automatic rate at the present mean stress, before the ramp (>= 0).
    double automatic_rate(const engine::Simulation& sim) const;

    bool cell_ = false;
    int axial_ = 2;               // z, in the plane y
    double lateral_share_ = 0.5;  // a lateral length's share of the axial rate at constant volume
    bool lateral_follows_volume_ = false;  // undrained and shear probe
    double rate_ = 0.0;                    // natural axial strain rate, compression positive
    double sense_ = 1.0;                   // +1 compression, -1 extension
    std::optional<double> target_inertia_number_, max_rate_;
    prep::GrainScale grains_;
    double start_time_ = 0.0;
    std::optional<double> max_platen_speed_;
    std::optional<WallRef> platen_;
    std::vector<WallRef> lateral_;
    std::array<int, 3> lateral_per_axis_{};  // moving lateral walls per axis
};

}  // namespace grainlab::lab
