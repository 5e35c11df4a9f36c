#include "grainlab/campaign/calibration_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "grainlab/campaign/toml_input.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/units.hpp"

namespace grainlab::campaign {
namespace {

Parameter read_parameter(io::TableReader& t, const std::vector<Parameter>& before) {
    t.accept_only({"name", "key", "range", "scale", "times"});
    Parameter p;
    p.name = t.string("name");
    p.key = t.string("key");
    const ValueRange range = read_range(t);
    p.low = range.low;
    p.high = range.high;
    p.unit = range.unit;
    p.log_scale = range.log_scale;
    if (const auto other = t.optional_string("times")) {
        for (std::size_t k = 0; k < before.size(); ++k)
            if (before[k].name == *other) p.times = static_cast<int>(k);
        if (p.times < 0)
            t.fail("times", "the name of a parameter listed before this one",
                   fmt::format("\"{}\"", *other));
        if (!p.unit.empty())
            t.fail("range", "bare numbers (a ratio that multiplies another parameter)",
                   fmt::format("a range in {}", p.unit));
        p.unit = before[static_cast<std::size_t>(p.times)].unit;
    }
    return p;
}

// The points of a laboratory curve (a CSV with the columns x and y) within [x_min, x_max].
void read_curve(io::TableReader& t, const std::filesystem::path& file, Target& target) {
    const std::filesystem::path path = file.parent_path() / t.string("curve");
    if (const auto why = io::why_not_a_file(path))
        t.fail("curve", "an existing CSV file (relative to the calibration file)", *why);
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
    std::size_t xi = header.size(), yi = header.size();
    for (std::size_t k = 0; k < header.size(); ++k) {
        if (header[k] == target.x) xi = k;
        if (header[k] == target.y) yi = k;
    }
    if (xi == header.size() || yi == header.size())
        t.fail("curve", fmt::format("a CSV with the columns {} and {}", target.x, target.y),
               fmt::format("{} with the header '{}'", path.string(), fmt::join(header, ",")));
    for (std::size_t row = 2; std::getline(in, line); ++row) {
        if (line.empty()) continue;
        std::vector<std::string> cells;
        for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(line);
        try {
            const double x = std::stod(cells.at(xi)), y = std::stod(cells.at(yi));
            if (x >= target.x_min && x <= target.x_max) {
                target.curve_x.push_back(x);
                target.curve_y.push_back(y);
            }
        } catch (const std::exception&) {
            throw InputError(fmt::format("{}:{}: expected numbers in the columns {} and {}",
                                         path.string(), row, target.x, target.y));
        }
    }
    if (target.curve_x.size() < 2)
        t.fail("range", fmt::format("a range holding at least 2 points of {}", path.string()),
               fmt::format("{} points", target.curve_x.size()));
}

Target read_target(io::TableReader& t, const std::filesystem::path& file) {
    t.accept_only({"result", "value", "weight", "curve", "stage", "x", "y", "range"});
    Target target;
    target.weight = t.quantity_or("weight", io::dimension::none, 1.0, io::Bounds::positive());
    if (t.has("result") == t.has("curve"))
        t.fail("result", "either result (a results.csv column) or curve (a CSV)",
               t.has("result") ? "both" : "neither");
    if (t.has("result")) {
        target.result = target.name = t.string("result");
        const toml::node* v = t.node("value");
        if (!v) t.fail_missing("value", "the target value (a number in SI, or with its unit)");
        target.value = v->is_string() ? io::parse_quantity(*v->value<std::string>()).value
                                      : v->value<double>().value_or(0.0);
        if (!(std::abs(target.value) > 0.0))
            t.fail("value", "a non-zero target (the error is relative to it)", io::describe_node(*v));
        return target;
    }
    target.stage = t.string("stage");
    target.x = t.optional_string("x").value_or("axial_strain");
    target.y = t.string("y");
    target.name = target.stage + "." + target.y;
    const toml::node* r = t.node("range");
    const auto* a = r ? r->as_array() : nullptr;
    if (a && a->size() == 2 && a->get(0)->is_number() && a->get(1)->is_number()) {
        target.x_min = a->get(0)->value<double>().value_or(0.0);
        target.x_max = a->get(1)->value<double>().value_or(0.0);
    } else if (r) {
        t.fail("range", "[x_min, x_max], two numbers", io::describe_node(*r));
    } else {
        target.x_min = -HUGE_VAL;
        target.x_max = HUGE_VAL;
    }
    read_curve(t, file, target);
    return target;
}

}  // namespace

double Parameter::value_at(double u) const {
    return log_scale ? low * std::pow(high / low, u) : low + (high - low) * u;
}

CalibrationFile read_calibration(const std::filesystem::path& file) {
    toml::table document = read_toml_file(file, "calibration file");
    io::TableReader root(document, file.string(), "");
    root.accept_only({"calibration", "parameters", "targets"});
    CalibrationFile cf;
    cf.file = file;
    io::TableReader c = root.table("calibration");
    c.accept_only({"scenario", "algorithm", "initial_design", "seed", "max_evaluations",
                   "time_budget", "tolerance", "threads"});
    cf.scenario = read_scenario_path(c, file, "calibration");
    cf.algorithm = c.optional_string("algorithm").value_or("bobyqa");
    if (cf.algorithm != "bobyqa" && cf.algorithm != "cobyla" && cf.algorithm != "neldermead")
        c.fail("algorithm", "\"bobyqa\", \"cobyla\" or \"neldermead\"",
               fmt::format("\"{}\"", cf.algorithm));
    cf.initial_design = static_cast<std::size_t>(c.optional_integer("initial_design", 2, 10000).value_or(6));
    cf.seed = static_cast<std::uint64_t>(c.optional_integer("seed", 0).value_or(1));
    cf.max_evaluations = static_cast<std::size_t>(c.optional_integer("max_evaluations", 2, 100000).value_or(30));
    cf.time_budget = c.optional_quantity("time_budget", io::dimension::time, io::Bounds::positive());
    cf.tolerance = c.quantity_or("tolerance", io::dimension::none, 1e-3, io::Bounds::positive());
    cf.threads = static_cast<int>(c.optional_integer("threads", 1, 1024).value_or(1));
    for (auto& t : root.array_of_tables("parameters")) cf.parameters.push_back(read_parameter(t, cf.parameters));
    if (cf.parameters.empty()) root.fail_missing("parameters", "at least one [[parameters]] table");
    for (auto& t : root.array_of_tables("targets")) cf.targets.push_back(read_target(t, file));
    if (cf.targets.empty()) root.fail_missing("targets", "at least one [[targets]] table");
    if (cf.initial_design > cf.max_evaluations)
        c.fail("initial_design", fmt::format("at most max_evaluations ({})", cf.max_evaluations),
               std::to_string(cf.initial_design));
    return cf;
}

}  // namespace grainlab::campaign
