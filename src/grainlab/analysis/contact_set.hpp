#pragma once
// A snapshot of the interparticle contacts, as views over structure-of-arrays columns: the
// input of the micromechanical measures (fabric, rose diagrams, sliding fraction). One entry
// per contact in every non-empty column.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "grainlab/core/vec3.hpp"

namespace grainlab::analysis {

struct ContactSet {
    std::span<const Vec3> direction;           // branch vector or contact normal (any length)
    std::span<const double> normal_force;      // |F_n|
    std::span<const double> tangential_force;  // |F_t|
    std::span<const std::uint8_t> sliding;     // 1 where |F_t trial| > mu |F_n| (paper 002, eq 29)
    std::span<const double> friction_dissipation;  // accumulated E_f_j (paper 002, eq 30), J

    std::size_t size() const { return direction.size(); }

    // Throws unless `column` has one value per contact direction.
    template <class T>
    void require(std::span<const T> column, const char* name) const {
        if (column.size() != direction.size())
            throw std::invalid_argument(std::string("contact column ") + name + " has " +
                                        std::to_string(column.size()) + " entries, expected " +
                                        std::to_string(direction.size()));
    }
};

// Fraction of contacts that slide; 0 without contacts.
inline double sliding_fraction(std::span<const std::uint8_t> sliding) {
    if (sliding.empty()) return 0.0;
    std::size_t n = 0;
    for (auto s : sliding) n += s ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(sliding.size());
}

}  // namespace grainlab::analysis
