#include "grainlab/core/particles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <numbers>
#include <numeric>

namespace grainlab {

std::size_t ParticleStore::add_sphere(const Vec3& x, double r, double density,
                                      std::uint16_t material_id, const Vec3& v, const Vec3& w) {
    if (material_id >= material_density.size())
        material_density.resize(material_id + 1, std::numeric_limits<double>::quiet_NaN());
    double& stored = material_density[material_id];
    if (std::isnan(stored))
        stored = density;
    else if (stored != density)
        throw std::invalid_argument(fmt::format(
            "material {} has density {} kg/m^3, a sphere of it was added with {} kg/m^3",
            material_id, stored, density));
    id.push_back(static_cast<ParticleId>(id.size()));
    material.push_back(material_id);
    radius.push_back(r);
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(w);
    force.push_back({});
    torque.push_back({});
    return id.size() - 1;
}

namespace {
// A fresh array per field, so that every field keeps exactly its size as capacity (a reused
// scratch buffer would carry the spare capacity of push_back growth from field to field).
template <class T>
void apply_order(std::vector<T>& values, std::span<const std::size_t> order) {
    std::vector<T> reordered(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
    values.swap(reordered);
}
}  // namespace

void ParticleStore::select(std::span<const std::size_t> order) {
    apply_order(id, order);
    apply_order(material, order);
    apply_order(radius, order);
    apply_order(position, order);
    apply_order(velocity, order);
    apply_order(angular_velocity, order);
    apply_order(force, order);
    apply_order(torque, order);
    if (ellipses()) {
        apply_order(semi_minor, order);
        apply_order(orientation, order);
    }
}

void ParticleStore::permute(std::span<const std::size_t> order) { select(order); }

double ParticleStore::solid_volume() const {
    double v = 0.0;
    for (std::size_t i = 0; i < size(); ++i) {
        const double r = radius[i];
        v += discs ? std::numbers::pi * r * minor_axis(i) : 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    return v;
}

std::vector<std::size_t> ParticleStore::id_order() const {
    std::vector<std::size_t> order(size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    return order;
}

}  // namespace grainlab
