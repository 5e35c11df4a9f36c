#include "grainlab/analysis/coordination_number.hpp"

#include <stdexcept>

namespace grainlab::analysis {

CoordinationNumbers coordination_numbers(std::span<const std::uint32_t> contacts_per_particle) {
    CoordinationNumbers c;
    c.particles = contacts_per_particle.size();
    std::size_t ends = 0;
    for (auto k : contacts_per_particle) {
        ends += k;
        c.without_contact += k == 0 ? 1 : 0;
        c.with_one_contact += k == 1 ? 1 : 0;
    }
    if (ends % 2 != 0)
        throw std::invalid_argument("contact counts add up to an odd number of contact ends");
    c.contacts = ends / 2;
    if (c.particles > 0)
        c.coordination = static_cast<double>(ends) / static_cast<double>(c.particles);
    const std::size_t load_bearing = c.particles - c.without_contact - c.with_one_contact;
    if (load_bearing > 0)  // Thornton (2000)
        c.mechanical_coordination =
            static_cast<double>(ends - c.with_one_contact) / static_cast<double>(load_bearing);
    return c;
}

std::vector<std::uint32_t> contacts_per_particle(
    std::span<const std::pair<std::size_t, std::size_t>> contact_pairs,
    std::size_t particle_count) {
    std::vector<std::uint32_t> counts(particle_count, 0);
    for (const auto& [i, j] : contact_pairs) {
        if (i >= particle_count || j >= particle_count || i == j)
            throw std::invalid_argument(
                "a contact pair must join two distinct particles of the set");
        ++counts[i];
        ++counts[j];
    }
    return counts;
}

}  // namespace grainlab::analysis
