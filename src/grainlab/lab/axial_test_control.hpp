#pragma once
// The boundary control of an axial test along z (paper 000: a cube with servo walls; paper
// 001: a cylinder with platens and a radial servo wall; paper 002: a periodic cell):
//   drained triaxial   the lateral boundaries hold the confining stress (servo),
//   undrained          the lateral boundaries follow so that the volume stays constant,
//   oedometer          the lateral boundaries stay put (no lateral strain),
//   shear probe        as undrained (a constant-volume, purely deviatoric probe),
// while the axial strain is driven at a constant natural rate (compression, or extension).
// A periodic cell is given the matching per-axis loading once; walls get their velocities
// before every step from the sample's present extents, the platen capped at
// max_platen_speed.
#include <optional>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"

namespace grainlab::lab {

class AxialTestControl {
  public:
    // `apply`: sets servos and velocities (or the cell loading) for `stage`. `attach`: only
    // finds the boundaries, for a test resumed from a state saved while it ran (which holds
    // those settings, and the cell's present strain rates, which applying would reset).
    enum class Setup { apply, attach };

    // Throws InputError when the boundaries cannot run the test (no platen normal to z, no
    // lateral servo walls).
    AxialTestControl(engine::Simulation& sim, const io::Stage& stage, Setup setup = Setup::apply);

    // Wall velocities for the coming step (nothing to do for a periodic cell).
    void before_step(engine::Simulation& sim) const;

  private:
    enum class Kind { plane, cylinder, mesh };
    struct WallRef {
        Kind kind;
        std::size_t index;
        int axis;  // 0, 1 (lateral planes and meshes), 2 (platen); the cylinder is radial
    };

    void set_compression_speed(engine::Simulation& sim, const WallRef& w, double speed) const;

    bool cell_ = false;
    bool lateral_follows_volume_ = false;  // undrained and shear probe
    double rate_ = 0.0;                    // natural axial strain rate, compression positive
    std::optional<double> max_platen_speed_;
    std::optional<WallRef> platen_;
    std::vector<WallRef> lateral_;
    std::array<int, 3> lateral_per_axis_{};  // moving lateral walls per axis
};

}  // namespace grainlab::lab
