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
    std::vector<double> inertia;  // moment of inertia, 2/5 m r^2 for a solid sphere
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> angular_velocity;
    std::vector<Vec3> force;
    std::vector<Vec3> torque;

    std::size_t size() const { return id.size(); }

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
