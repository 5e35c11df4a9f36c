#pragma once
// Taguchi's standard orthogonal arrays (Taguchi 1987, "System of Experimental Design";
// Phadke 1989, "Quality Engineering Using Robust Design", appendix C): L4 (2^3), L8 (2^7),
// L12 (2^11), L16 (2^15), L9 (3^4), L27 (3^13) and L18 (2^1 x 3^7). In every pair of
// columns each combination of levels occurs equally often, so the main effect of a factor
// is the mean over its level with every other factor balanced.
//
// Construction: the two- and three-level arrays are the linear codes over GF(2) and GF(3)
// of their base columns (L8: columns a, b, a+b, c, a+c, b+c, a+b+c, Taguchi's order), L12
// is Plackett and Burman's cyclic array (1946), L18 is written out as tabulated. Levels are
// 0-based here (Taguchi writes 1, 2, 3).
#include <cstddef>
#include <string>
#include <vector>

namespace grainlab::campaign {

struct OrthogonalArray {
    std::string name;                    // "L9"
    std::vector<int> levels;             // per column: 2 or 3
    std::vector<std::vector<int>> rows;  // rows[run][column], 0-based levels
};

// The array named `name` ("L4", ..., "L27"); throws std::invalid_argument for another name.
OrthogonalArray orthogonal_array(const std::string& name);

// The names of the standard arrays, smallest first.
const std::vector<std::string>& orthogonal_array_names();

// The smallest standard array with at least `two_level` columns of 2 levels and
// `three_level` of 3; empty name when none has them.
std::string smallest_orthogonal_array(std::size_t two_level, std::size_t three_level);

}  // namespace grainlab::campaign
