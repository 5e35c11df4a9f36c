#pragma once
// Particle storage in structure-of-arrays form. A particle's storage index changes when the
// neighbour search sorts particles spatially; its `id` never does, so contact history and
// output can follow a particle through any reordering.
#include <cstdint>
#include <span>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab {

using ParticleId = std::uint32_t;

struct ParticleStore {
    std::vector<ParticleId> id;
    std::vector<std::uint16_t> material;
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> angular_velocity;
    std::vector<Vec3> force;
    std::vector<Vec3> torque;

    std::size_t size() const { return id.size(); }

    // Every particle is a solid sphere, so its moment of inertia is derived from its mass and
    // radius rather than stored (8 bytes per particle); the same expression everywhere, so
    // every reader sees the same value.
    static double sphere_inertia(double m, double r) { return 0.4 * m * r * r; }
    double inertia(std::size_t i) const { return sphere_inertia(mass[i], radius[i]); }

    // Appends a solid sphere of the given density; returns its storage index.
    std::size_t add_sphere(const Vec3& x, double r, double density, std::uint16_t material_id,
                           const Vec3& v = {}, const Vec3& w = {});

    // Reorders every array so that new index k holds the particle previously at order[k].
    void permute(std::span<const std::size_t> order);
    // Keeps only the particles at the storage indices `kept`, new index k holding the one
    // previously at kept[k] (permute is select with every index).
    void select(std::span<const std::size_t> kept);

    // Storage indices in ascending id order (the order of output files).
    std::vector<std::size_t> id_order() const;

    double solid_volume() const;
};

}  // namespace grainlab
