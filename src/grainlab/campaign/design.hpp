#pragma once
// A campaign's design: its factors (scenario key paths, as --set takes them, with levels
// written as in a scenario) and the variants that set them, one ordinary `grainlab run`
// each (DESIGN.md: a run never knows it is part of a campaign).
//   taguchi          a standard orthogonal array (campaign/orthogonal_arrays.hpp), named or
//                    the smallest that holds the factors' levels
//   full_factorial   every combination of levels, the first factor varying slowest
//   latin_hypercube  n variants, each factor's range cut into n strata of equal
//                    probability, one value in each (McKay, Beckman and Conover 1979), the
//                    strata paired at random from the seed; linear or log scale
//   table            the rows written out, 1-based level numbers (as paper 000's Table 1)
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grainlab/io/scenario_override.hpp"

namespace grainlab::campaign {

// One level of a factor: the key paths it sets and their values as TOML text ("\"100 kPa\"",
// "0.3"), and how results.csv shows it.
struct Level {
    std::vector<io::ScenarioOverride> sets;
    std::string label;
};

struct Factor {
    std::string name;          // the column of results.csv
    std::vector<Level> levels;  // discrete designs
    // latin_hypercube: the key, the range in SI (or bare numbers) and its unit for the text.
    std::string key;
    double low = 0.0, high = 0.0;
    std::string unit;  // SI unit of the range ("Pa"), empty for bare numbers
    bool log_scale = false;
};

enum class DesignKind { taguchi, full_factorial, latin_hypercube, table };

struct Design {
    DesignKind kind = DesignKind::full_factorial;
    std::string array;                   // taguchi: the array used
    std::vector<std::vector<int>> rows;  // table: 0-based level of each factor per variant
    std::size_t samples = 0;             // latin_hypercube
    std::uint64_t seed = 1;
};

struct Variant {
    std::string id;                  // "01", "02", ...: its folder runs/<id>/
    std::vector<int> levels;         // 0-based level per factor (-1: a sampled value)
    std::vector<std::string> labels; // per factor, as results.csv shows it
    std::vector<io::ScenarioOverride> overrides;
};

const char* design_name(DesignKind kind);

// `n` points of the unit cube of `dimensions` dimensions, one in each of the n strata of
// every coordinate, the strata paired at random from `seed` (McKay et al. 1979).
std::vector<std::vector<double>> latin_hypercube_points(std::size_t n, std::size_t dimensions,
                                                        std::uint64_t seed);

// The variants of `design` over `factors`, in a fixed order (the same campaign gives the
// same variants); a taguchi design without an array gets the one chosen. Throws InputError (with `where` for the file) when the design cannot hold
// the factors (an array without enough columns of their levels, a table row of the wrong
// length or with a level that does not exist).
std::vector<Variant> make_variants(Design& design, const std::vector<Factor>& factors,
                                   const std::string& where);

}  // namespace grainlab::campaign
