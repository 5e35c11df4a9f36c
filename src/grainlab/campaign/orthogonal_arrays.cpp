#include "grainlab/campaign/orthogonal_arrays.hpp"

#include <stdexcept>

namespace grainlab::campaign {
namespace {

// Every combination of `base` base columns over GF(p) whose last nonzero coefficient is 1
// (the others are those times a constant: the same partition of the runs), in Taguchi's
// column order: base column k, then c x (each column before) + column k, c = 1 .. p-1. This
// gives the tabulated L4, L8 and L9 level for level (L9's fourth column is 2a + b).
OrthogonalArray linear_array(const std::string& name, int p, int base) {
    std::vector<std::vector<int>> coefficients;
    for (int k = 0; k < base; ++k) {
        std::vector<int> unit(base, 0);
        unit[k] = 1;
        const std::size_t before = coefficients.size();
        coefficients.push_back(unit);
        for (std::size_t j = 0; j < before; ++j)
            for (int c = 1; c < p; ++c) {
                std::vector<int> combined = coefficients[j];
                for (int& v : combined) v = v * c % p;
                combined[k] = 1;
                coefficients.push_back(combined);
            }
    }
    OrthogonalArray a{name, std::vector<int>(coefficients.size(), p), {}};
    int runs = 1;
    for (int k = 0; k < base; ++k) runs *= p;
    for (int run = 0; run < runs; ++run) {
        std::vector<int> digits(base);
        for (int k = base - 1, r = run; k >= 0; --k, r /= p) digits[k] = r % p;  // a slowest
        std::vector<int> row;
        for (const auto& c : coefficients) {
            int level = 0;
            for (int k = 0; k < base; ++k) level += c[k] * digits[k];
            row.push_back(level % p);
        }
        a.rows.push_back(row);
    }
    return a;
}

// Plackett and Burman (1946): the cyclic shifts of + + - + + + - - - + -, then all minus.
OrthogonalArray l12() {
    const int generator[11] = {0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 1};
    OrthogonalArray a{"L12", std::vector<int>(11, 2), {}};
    for (int shift = 0; shift < 11; ++shift) {
        std::vector<int> row(11);
        for (int c = 0; c < 11; ++c) row[c] = generator[(c + 11 - shift) % 11];
        a.rows.push_back(row);
    }
    a.rows.push_back(std::vector<int>(11, 1));
    return a;
}

// As tabulated (Phadke 1989, table C.6), levels written 1-based there.
OrthogonalArray l18() {
    const int table[18][8] = {
        {1, 1, 1, 1, 1, 1, 1, 1}, {1, 1, 2, 2, 2, 2, 2, 2}, {1, 1, 3, 3, 3, 3, 3, 3},
        {1, 2, 1, 1, 2, 2, 3, 3}, {1, 2, 2, 2, 3, 3, 1, 1}, {1, 2, 3, 3, 1, 1, 2, 2},
        {1, 3, 1, 2, 1, 3, 2, 3}, {1, 3, 2, 3, 2, 1, 3, 1}, {1, 3, 3, 1, 3, 2, 1, 2},
        {2, 1, 1, 3, 3, 2, 2, 1}, {2, 1, 2, 1, 1, 3, 3, 2}, {2, 1, 3, 2, 2, 1, 1, 3},
        {2, 2, 1, 2, 3, 1, 3, 2}, {2, 2, 2, 3, 1, 2, 1, 3}, {2, 2, 3, 1, 2, 3, 2, 1},
        {2, 3, 1, 3, 2, 3, 1, 2}, {2, 3, 2, 1, 3, 1, 2, 3}, {2, 3, 3, 2, 1, 2, 3, 1}};
    OrthogonalArray a{"L18", {2, 3, 3, 3, 3, 3, 3, 3}, {}};
    for (const auto& row : table) {
        std::vector<int> levels;
        for (int v : row) levels.push_back(v - 1);
        a.rows.push_back(levels);
    }
    return a;
}

}  // namespace

const std::vector<std::string>& orthogonal_array_names() {
    static const std::vector<std::string> names{"L4", "L8", "L9", "L12", "L16", "L18", "L27"};
    return names;
}

OrthogonalArray orthogonal_array(const std::string& name) {
    if (name == "L4") return linear_array(name, 2, 2);
    if (name == "L8") return linear_array(name, 2, 3);
    if (name == "L16") return linear_array(name, 2, 4);
    if (name == "L9") return linear_array(name, 3, 2);
    if (name == "L27") return linear_array(name, 3, 3);
    if (name == "L12") return l12();
    if (name == "L18") return l18();
    throw std::invalid_argument("no standard orthogonal array " + name);
}

std::string smallest_orthogonal_array(std::size_t two_level, std::size_t three_level) {
    for (const std::string& name : orthogonal_array_names()) {
        const OrthogonalArray a = orthogonal_array(name);
        std::size_t twos = 0, threes = 0;
        for (int l : a.levels) (l == 2 ? twos : threes) += 1;
        if (twos >= two_level && threes >= three_level) return name;
    }
    return {};
}

}  // namespace grainlab::campaign
