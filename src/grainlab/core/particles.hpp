#pragma once
// Particle storage in structure-of-arrays form. A particle's storage index changes when the
// neighbour search sorts particles spatially; its `id` never does, so contact history and
// output can follow a particle through any reordering.
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab {

using ParticleId = std::uint32_t;

struct ParticleStore {
    std::vector<ParticleId> id;
    std::vector<std::uint16_t> material;
    std::vector<double> radius;
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> angular_velocity;
    std::vector<Vec3> force;
    std::vector<Vec3> torque;

    // The density of each material number in use (kg/m^3), NaN for numbers not in use.
    std::vector<double> material_density;

    std::size_t size() const { return id.size(); }

    // 2D ([simulation] dimension = 2): every particle is a disc of unit thickness (1 m) in
    // the x-y plane, so masses are per metre of thickness (density in kg/m^3 over 1 m: the
    // density per unit area in kg/m^2), forces per metre (N/m) and stresses per unit length
    // of boundary (N/m, numerically Pa over the unit thickness).
    bool discs = false;

    // 2D ellipses (paper 003): each particle's semi-minor axis b and orientation (the angle
    // of its semi-major axis, `radius`, from x, counter-clockwise, rad), or both empty when
    // the sample holds none. A disc among ellipses has b = radius. The semi-major axis bounds
    // the body, so the neighbour search reads `radius` as for discs.
    std::vector<double> semi_minor, orientation;
    bool ellipses() const { return !semi_minor.empty(); }
    double minor_axis(std::size_t i) const { return ellipses() ? semi_minor[i] : radius[i]; }

    // Every particle is a solid sphere (a disc or an ellipse in 2D) of its material's density,
    // so its mass and moment of inertia are derived from its axes rather than stored (16 bytes
    // per particle); the same expressions everywhere, so every reader sees the same values.
    static double body_mass(double density, double r, bool discs) {
        return discs ? density * std::numbers::pi * r * r
                     : density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    static double body_inertia(double m, double r, bool discs) {
        return (discs ? 0.5 : 0.4) * m * r * r;  // about the disc's axis; the sphere's
    }
    // An ellipse of semi-axes a, b: m = rho pi a b, I = m (a^2 + b^2) / 4 about its centre.
    static double ellipse_mass(double density, double a, double b) {
        return density * std::numbers::pi * a * b;
    }
    static double ellipse_inertia(double m, double a, double b) { return 0.25 * m * (a * a + b * b); }
    double mass(std::size_t i) const {
        if (ellipses()) return ellipse_mass(material_density[material[i]], radius[i], semi_minor[i]);
        return body_mass(material_density[material[i]], radius[i], discs);
    }
    // The moment of inertia of particle i of mass `m` (its mass(i), passed where known).
    double inertia(std::size_t i, double m) const {
        if (ellipses()) return ellipse_inertia(m, radius[i], semi_minor[i]);
        return body_inertia(m, radius[i], discs);
    }
    double inertia(std::size_t i) const { return inertia(i, mass(i)); }

    // Appends a solid sphere of the given density; returns its storage index. Every sphere of
    // one material has that material's density: a different one is an std::invalid_argument.
    std::size_t add_sphere(const Vec3& x, double r, double density, std::uint16_t material_id,
                           const Vec3& v = {}, const Vec3& w = {});

    // Reorders every array so that new index k holds the particle previously at order[k].
    void permute(std::span<const std::size_t> order);
    // Keeps only the particles at the storage indices `kept`, new index k holding the one
    // previously at kept[k] (permute is select with every index).
    void select(std::span<const std::size_t> kept);

    // Storage indices in ascending id order (the order of output files).
    std::vector<std::size_t> id_order() const;

    // Sum of the particles' volumes (m^3); in 2D their areas times the unit thickness.
    double solid_volume() const;
};

}  // namespace grainlab
