#pragma once
// The second body of a listed pair and the periodic image it is seen in, packed in one 32-bit
// word: the image code (0..26, boundary::ImageCode) in the top 5 bits, the storage index in the
// 27 below. The pair list keeps one such word per pair instead of an index and a separate
// image byte (which the vector's alignment made a byte of its own per pair).
#include <cstddef>
#include <cstdint>

#include "grainlab/boundary/periodic_box.hpp"

namespace grainlab::neighbor {

inline constexpr int partner_index_bits = 27;
inline constexpr std::uint32_t partner_index_mask = (std::uint32_t{1} << partner_index_bits) - 1;
// Particles a pair list can index: 134,217,728.
inline constexpr std::size_t max_listed_particles = std::size_t{1} << partner_index_bits;
static_assert(27 <= (std::uint32_t{1} << (32 - partner_index_bits)),
              "the 27 image codes must fit in the bits above the index");

inline std::uint32_t pack_partner(std::uint32_t j, boundary::ImageCode image) {
    return j | (static_cast<std::uint32_t>(image) << partner_index_bits);
}
inline std::uint32_t partner_index(std::uint32_t packed) { return packed & partner_index_mask; }
inline boundary::ImageCode partner_image(std::uint32_t packed) {
    return static_cast<boundary::ImageCode>(packed >> partner_index_bits);
}

}  // namespace grainlab::neighbor
