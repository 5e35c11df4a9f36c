#include "grainlab/campaign/toml_input.hpp"

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/units.hpp"

namespace grainlab::campaign {
namespace {

// A range bound: a bare number, or "<number> <unit>" (read in SI).
io::Quantity range_bound(io::TableReader& t, const toml::node& n) {
    if (n.is_number()) return {n.value<double>().value_or(0.0), {}};
    if (const auto* s = n.as_string()) {
        try {
            return io::parse_quantity(s->get());
        } catch (const io::QuantitySyntaxError& e) {
            t.fail("range", "a number or a quantity with its unit",
                   fmt::format("\"{}\": {}", s->get(), e.what()));
        }
    }
    t.fail("range", "two numbers or quantities [low, high]", io::describe_node(n));
}

}  // namespace

toml::table read_toml_file(const std::filesystem::path& file, const std::string& what) {
    if (const auto why = io::why_not_a_file(file))
        throw InputError(fmt::format("{}: cannot read the {}: {}", file.string(), what, *why));
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: malformed TOML: {}", file.string(),
                                     e.source().begin.line, e.source().begin.column,
                                     e.description()));
    }
}

ValueRange read_range(io::TableReader& t) {
    const toml::node* r = t.node("range");
    const auto* a = r ? r->as_array() : nullptr;
    if (!a || a->size() != 2)
        t.fail("range", "[low, high]", r ? io::describe_node(*r) : "none");
    const io::Quantity lo = range_bound(t, *a->get(0)), hi = range_bound(t, *a->get(1));
    if (!(lo.dimension == hi.dimension) || !(hi.value > lo.value))
        t.fail("range", "a low bound below the high one, in the same dimension",
               io::describe_node(*r));
    ValueRange range{lo.value, hi.value, io::si_unit(lo.dimension), false};
    const std::string scale = t.optional_string("scale").value_or("linear");
    if (scale != "linear" && scale != "log")
        t.fail("scale", "\"linear\" or \"log\"", fmt::format("\"{}\"", scale));
    range.log_scale = scale == "log";
    if (range.log_scale && !(range.low > 0.0))
        t.fail("range", "positive bounds for a log scale", io::describe_node(*r));
    return range;
}

std::string value_text(double value, const std::string& unit) {
    return unit.empty() ? fmt::format("{}", value) : fmt::format("\"{} {}\"", value, unit);
}

std::filesystem::path read_scenario_path(io::TableReader& t, const std::filesystem::path& file,
                                         const std::string& what) {
    const std::filesystem::path scenario = file.parent_path() / t.string("scenario");
    if (const auto why = io::why_not_a_file(scenario))
        t.fail("scenario", "an existing scenario file (relative to the " + what + " file)", *why);
    return scenario;
}

}  // namespace grainlab::campaign
