#include "graded_assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"

namespace grainlab::bench {
namespace {

// Radius with number density ~ r^-4.5 on [1, ratio] (inverse of its distribution function).
double graded_radius(double u, double ratio) {
    if (ratio <= 1.0) return 0.9 + 0.2 * u;
    constexpr double tail_exponent = 3.5;
    const double tail = 1.0 - std::pow(ratio, -tail_exponent);
    return std::pow(1.0 - u * tail, -1.0 / tail_exponent);
}

// Spheres registered in every cell their bounding box touches, so that an overlap test
// only looks at the cells of the candidate's own bounding box.
class OverlapGrid {
  public:
    OverlapGrid(double length, double cell) : cells_(std::max(1, int(length / cell))) {
        cell_ = length / cells_;
        members_.resize(std::size_t(cells_) * cells_ * cells_);
    }

    void for_cells(const Vec3& x, double r, const std::function<void(std::size_t)>& f) const {
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = int(std::floor((x[a] - r) / cell_));
            hi[a] = std::min(int(std::floor((x[a] + r) / cell_)), lo[a] + cells_ - 1);
        }
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int w = lo[0]; w <= hi[0]; ++w)
                    f((std::size_t(wrap(z)) * cells_ + wrap(y)) * cells_ + wrap(w));
    }
    std::vector<std::uint32_t>& members(std::size_t c) { return members_[c]; }
    const std::vector<std::uint32_t>& members(std::size_t c) const { return members_[c]; }

  private:
    int wrap(int c) const { return ((c % cells_) + cells_) % cells_; }
    int cells_;
    double cell_ = 0.0;
    std::vector<std::vector<std::uint32_t>> members_;
};

}  // namespace

DensePacking graded_assembly(const GradedAssemblySpec& spec, const contact::Material& material,
                             double skin) {
    std::mt19937_64 rng(spec.seed);
    auto uniform = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };
    std::vector<double> radius(spec.particles);
    double solid = 0.0;
    for (double& r : radius) {
        r = spec.smallest_radius * graded_radius(uniform(), spec.size_ratio);
        solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    std::sort(radius.begin(), radius.end(), std::greater<>());
    // The grading's full width is present: the largest grain is ratio x r_min.
    if (spec.size_ratio > 1.0) {
        const double largest = spec.size_ratio * spec.smallest_radius;
        solid += 4.0 / 3.0 * std::numbers::pi * (std::pow(largest, 3) - std::pow(radius[0], 3));
        radius[0] = largest;
    }
    const double length = std::cbrt(solid / spec.solid_fraction);

    DensePacking p;
    p.box.origin = {0, 0, 0};
    p.box.length = {length, length, length};
    p.box.periodic = {true, true, true};
    p.material = material;
    p.skin = skin;
    OverlapGrid grid(length, 4.0 * spec.smallest_radius);
    constexpr int attempts = 2000;
    for (double r : radius) {
        for (int t = 0; t < attempts; ++t) {
            const Vec3 x{uniform() * length, uniform() * length, uniform() * length};
            bool free = true;
            grid.for_cells(x, r, [&](std::size_t c) {
                for (std::uint32_t k : grid.members(c)) {
                    if (!free) return;
                    Vec3 d;
                    p.box.nearest_image(x, p.position[k], d);
                    const double reach = r + p.radius[k];
                    if (norm2(d) < reach * reach) free = false;
                }
            });
            if (!free) continue;
            const auto index = static_cast<std::uint32_t>(p.position.size());
            grid.for_cells(x, r, [&](std::size_t c) {
                auto& m = grid.members(c);
                if (m.empty() || m.back() != index) m.push_back(index);
            });
            p.position.push_back(x);
            p.radius.push_back(r);
            break;
        }
    }
    const std::vector<contact::Material> materials{material};
    const auto estimate =
        engine::estimate_time_step(contact::LawKind::hertz_mindlin, materials, make_particles(p));
    p.time_step = spec.time_step.value_or(engine::default_time_step_safety * estimate.stable);

    // Isotropic compression of the gas by the cell's stress servo, with local damping, then
    // the state at rest: a packing like the peers' (dense, loaded, still).
    engine::SimulationSettings settings;
    settings.time_step = p.time_step;
    settings.skin = skin;
    settings.damping.local_coefficient = spec.local_damping;
    settings.damping.viscous_rate = spec.viscous_damping_rate;
    // Frictionless, as the peers' packing was made: the fines then fill the voids between
    // the coarse grains instead of hanging as rattlers in a frictional skeleton.
    contact::Material preparation = material;
    preparation.friction = 0.0;
    engine::Simulation sim(make_particles(p), {preparation}, contact::LawKind::hertz_mindlin,
                           settings, p.box);
    boundary::CellLoading loading;
    for (auto& axis : loading.axes) {
        axis.mode = boundary::AxisControl::stress;
        axis.target_stress = spec.pressure;
    }
    loading.max_strain_rate = spec.strain_per_step / p.time_step;
    sim.set_cell_loading(loading);
    for (long s = 0; s < spec.compression_steps; ++s) sim.step();
    p.box = *sim.box();
    const ParticleStore& q = sim.particles();
    for (std::size_t i = 0; i < q.size(); ++i) {
        p.position[i] = q.position[i];
        p.radius[i] = q.radius[i];
    }
    return p;
}

DensePacking peer_like_packing(std::size_t particles, const DensePacking& reference,
                               std::uint64_t seed) {
    if (reference.size() == 0)
        throw InputError("peer_like_packing: the reference packing has no spheres");
    const auto [r_min, r_max] =
        std::minmax_element(reference.radius.begin(), reference.radius.end());
    GradedAssemblySpec spec;
    spec.particles = particles;
    spec.size_ratio = 1.0;  // radii uniform in 0.9 .. 1.1 x smallest_radius
    spec.smallest_radius = 0.5 * (*r_min + *r_max);
    spec.solid_fraction = 0.30;  // of the gas: random sequential addition places all easily
    spec.seed = seed;
    spec.time_step = reference.time_step;
    // Slow enough near jamming for a solid fraction of 0.635-0.64 and Z of 5.8-5.9 at 1 MPa
    // within the steps (faster compression, or local damping, jams it looser). The viscous
    // rate is the peers' (LAMMPS fix viscous 0.05 N s/m over the mass of a 1 mm sphere).
    spec.strain_per_step = 2e-5;
    spec.compression_steps = 20000;
    spec.local_damping = 0.0;
    spec.viscous_damping_rate = 4500.0;
    DensePacking p = graded_assembly(spec, reference.material, reference.skin);
    if (p.size() != particles)
        throw InputError(fmt::format("peer_like_packing: the random gas holds {} of {} spheres",
                                     p.size(), particles));
    p.gravity = reference.gravity;
    p.untimed_steps = reference.untimed_steps;
    p.timed_steps = reference.timed_steps;
    return p;
}

}  // namespace grainlab::bench
