#include "grainlab/io/grading_reader.hpp"

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"

namespace grainlab::io {
namespace {

namespace dim = dimension;

std::vector<double> read_numbers(TableReader& t, std::string_view key, Dimension d) {
    const toml::node* n = t.node(key);
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->empty()) t.fail(key, "a non-empty array", n ? describe_node(*n) : "nothing");
    std::vector<double> out;
    for (std::size_t k = 0; k < a->size(); ++k)
        out.push_back(t.to_quantity(*a->get(k), fmt::format("{}[{}]", t.path_of(key), k), d,
                                    Bounds::non_negative()));
    return out;
}

prep::GradingCurve read_curve(TableReader& t) {
    if (t.has("diameter")) return prep::MonodisperseGrading{t.quantity("diameter", dim::length, Bounds::positive())};
    if (t.has("diameter_min") || t.has("diameter_max"))
        return prep::UniformNumberGrading{t.quantity("diameter_min", dim::length, Bounds::positive()),
                                          t.quantity("diameter_max", dim::length, Bounds::positive())};
    if (t.has("d50") || t.has("cu"))
        return prep::UniformityGrading{t.quantity("d50", dim::length, Bounds::positive()),
                                       t.quantity("cu", dim::none, Bounds::positive())};
    if (t.has("sieves") || t.has("passing")) {
        if (!t.has("sieves")) t.fail_missing("sieves", "sieve sizes, e.g. [\"0.1 mm\", \"0.2 mm\"]");
        if (!t.has("passing")) t.fail_missing("passing", "percent passing by mass at each sieve");
        const auto sizes = read_numbers(t, "sieves", dim::length);
        const auto passing = read_numbers(t, "passing", dim::none);
        if (sizes.size() != passing.size())
            t.fail("passing", fmt::format("one percentage per sieve ({})", sizes.size()),
                   fmt::format("{}", passing.size()));
        prep::TabulatedGrading table;
        for (std::size_t k = 0; k < sizes.size(); ++k) table.sieves.push_back({sizes[k], passing[k]});
        return table;
    }
    t.fail_missing("diameter", "diameter, diameter_min and diameter_max, d50 and cu, or sieves "
                               "and passing");
}

}  // namespace

prep::GradingSpec read_grading(TableReader t) {
    t.accept_only({"diameter", "diameter_min", "diameter_max", "d50", "cu", "sieves", "passing",
                   "max_size_ratio"});
    prep::GradingSpec spec(read_curve(t),
                           t.optional_quantity("max_size_ratio", dim::none, Bounds::positive()));
    t.finish();  // keys of another grading kind
    try {
        prep::validate(spec);
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}: {}", t.file(), t.path(), e.what()));
    }
    return spec;
}

}  // namespace grainlab::io
