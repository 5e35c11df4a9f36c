#include "grainlab/campaign/design.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "grainlab/campaign/orthogonal_arrays.hpp"
#include "grainlab/campaign/toml_input.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::campaign {
namespace {

std::vector<std::vector<int>> full_factorial_rows(const std::vector<Factor>& factors) {
    std::vector<std::vector<int>> rows{{}};
    for (const Factor& f : factors) {
        std::vector<std::vector<int>> next;
        for (const auto& row : rows)
            for (int l = 0; l < static_cast<int>(f.levels.size()); ++l) {
                next.push_back(row);
                next.back().push_back(l);
            }
        rows = std::move(next);
    }
    return rows;
}

// The factors take the array's columns in order, each the first unused column of its
// number of levels (so a 2-level factor of L18 takes its first column).
std::vector<std::vector<int>> taguchi_rows(Design& design, const std::vector<Factor>& factors,
                                           const std::string& where) {
    std::size_t twos = 0, threes = 0;
    for (const Factor& f : factors) {
        if (f.levels.size() != 2 && f.levels.size() != 3)
            throw InputError(fmt::format("{}: factors '{}': expected 2 or 3 levels for a taguchi "
                                         "design, found {}",
                                         where, f.name, f.levels.size()));
        (f.levels.size() == 2 ? twos : threes) += 1;
    }
    if (design.array.empty()) design.array = smallest_orthogonal_array(twos, threes);
    if (design.array.empty())
        throw InputError(fmt::format("{}: campaign.design: no standard orthogonal array holds {} "
                                     "two-level and {} three-level factors",
                                     where, twos, threes));
    const OrthogonalArray a = orthogonal_array(design.array);
    std::vector<bool> used(a.levels.size(), false);
    std::vector<std::size_t> column_of;
    for (const Factor& f : factors) {
        std::size_t c = 0;
        while (c < a.levels.size() &&
               (used[c] || a.levels[c] != static_cast<int>(f.levels.size())))
            ++c;
        if (c == a.levels.size())
            throw InputError(fmt::format(
                "{}: campaign.array: {} has no free column of {} levels for factor '{}'", where,
                a.name, f.levels.size(), f.name));
        used[c] = true;
        column_of.push_back(c);
    }
    std::vector<std::vector<int>> rows;
    for (const auto& run : a.rows) {
        std::vector<int> row;
        for (std::size_t c : column_of) row.push_back(run[c]);
        rows.push_back(row);
    }
    return rows;
}

std::vector<Variant> latin_hypercube(const Design& design, const std::vector<Factor>& factors) {
    const auto points = latin_hypercube_points(design.samples, factors.size(), design.seed);
    std::vector<Variant> variants(design.samples);
    for (std::size_t v = 0; v < variants.size(); ++v)
        for (std::size_t k = 0; k < factors.size(); ++k) {
            const Factor& f = factors[k];
            const double u = points[v][k];
            const double value = f.log_scale ? f.low * std::pow(f.high / f.low, u)
                                             : f.low + (f.high - f.low) * u;
            variants[v].levels.push_back(-1);
            variants[v].labels.push_back(fmt::format("{}", value));
            variants[v].overrides.push_back({f.key, value_text(value, f.unit)});
        }
    return variants;
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube_points(std::size_t n, std::size_t dimensions,
                                                        std::uint64_t seed) {
    prep::RandomStream random(seed);
    std::vector<std::vector<double>> points(n, std::vector<double>(dimensions));
    for (std::size_t k = 0; k < dimensions; ++k) {
        std::vector<std::size_t> strata(n);
        std::iota(strata.begin(), strata.end(), 0);
        for (std::size_t i = n; i > 1; --i)  // Fisher-Yates, from the portable stream
            std::swap(strata[i - 1], strata[static_cast<std::size_t>(random.uniform() * i)]);
        for (std::size_t v = 0; v < n; ++v)
            points[v][k] = (static_cast<double>(strata[v]) + random.uniform()) / static_cast<double>(n);
    }
    return points;
}

const char* design_name(DesignKind kind) {
    switch (kind) {
        case DesignKind::taguchi: return "taguchi";
        case DesignKind::full_factorial: return "full_factorial";
        case DesignKind::latin_hypercube: return "latin_hypercube";
        case DesignKind::table: return "table";
    }
    return "?";
}

std::vector<Variant> make_variants(Design& design, const std::vector<Factor>& factors,
                                   const std::string& where) {
    std::vector<Variant> variants;
    if (design.kind == DesignKind::latin_hypercube) {
        variants = latin_hypercube(design, factors);
    } else {
        std::vector<std::vector<int>> rows =
            design.kind == DesignKind::taguchi ? taguchi_rows(design, factors, where)
            : design.kind == DesignKind::table ? design.rows
                                               : full_factorial_rows(factors);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            if (rows[r].size() != factors.size())
                throw InputError(fmt::format("{}: campaign.rows[{}]: expected {} level numbers "
                                             "(one per factor), found {}",
                                             where, r, factors.size(), rows[r].size()));
            Variant v;
            for (std::size_t k = 0; k < factors.size(); ++k) {
                const int l = rows[r][k];
                if (l < 0 || l >= static_cast<int>(factors[k].levels.size()))
                    throw InputError(fmt::format(
                        "{}: campaign.rows[{}][{}]: expected a level number from 1 to {} of "
                        "factor '{}', found {}",
                        where, r, k, factors[k].levels.size(), factors[k].name, l + 1));
                const Level& level = factors[k].levels[l];
                v.levels.push_back(l);
                v.labels.push_back(level.label);
                v.overrides.insert(v.overrides.end(), level.sets.begin(), level.sets.end());
            }
            variants.push_back(v);
        }
    }
    const int width = static_cast<int>(std::to_string(variants.size()).size());
    for (std::size_t k = 0; k < variants.size(); ++k)
        variants[k].id = fmt::format("{:0{}}", k + 1, std::max(width, 2));
    return variants;
}

}  // namespace grainlab::campaign
