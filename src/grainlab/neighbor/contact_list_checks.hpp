#pragma once
// Whether contact lists read from a saved state can be stepped: every index inside the arrays
// it indexes, every row and chunk boundary in order, every history slot inside its pool.
// A state's checksum proves that the file is the one written, not that the writer was
// grainlab (a forged or foreign state can carry a valid CRC-32C); these checks stand between
// such a file and an out-of-range access in the first step after the restore. Each returns
// what is wrong, in words for an InputError, or nothing when the lists are consistent.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::neighbor {

// The pair list of `particles` bodies: rows, partners, slots, chunks, blocks and pools
// (the pools' own free lists are checked as they are read: history_pool.hpp).
// `periodic`: whether partners may be periodic images.
std::optional<std::string> pair_list_inconsistency(const PairContacts& pairs,
                                                   std::size_t particles, bool periodic);

// The wall candidates of `walls` walls of one shape, wall w having `features_of(w)` features.
std::optional<std::string> wall_list_inconsistency(
    const WallContacts& contacts, std::size_t particles, std::size_t walls,
    const std::function<std::size_t(std::size_t)>& features_of);

}  // namespace grainlab::neighbor
