#include "grainlab/io/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/did_you_mean.hpp"

namespace grainlab::io {

bool Bounds::contains(double v) const {
    if (std::isnan(v)) return false;
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
}

std::string Bounds::describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi)
        return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
    if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", lo);
    if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "<=", hi);
    return {};
}

std::string describe_node(const toml::node& n) {
    if (const auto* s = n.as_string()) return fmt::format("\"{}\"", s->get());
    if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
    if (const auto* f = n.as_floating_point()) return fmt::format("{}", f->get());
    if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
    if (const auto* a = n.as_array())
        return a->size() == 1 ? "an array of 1 value"
                              : fmt::format("an array of {} values", a->size());
    if (n.is_table()) return "a table";
    return "a date or time";
}

namespace {

std::string expected_quantity(Dimension d, const Bounds& b) {
    const std::string what = d == dimension::none ? "a number" : describe(d);
    const std::string range = b.describe();
    return range.empty() ? what : what + " " + range;
}

}  // namespace

TableReader::TableReader(const toml::table& table, std::string file, std::string path)
    : table_(table), file_(std::move(file)), path_(std::move(path)) {}

std::string TableReader::path_of(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

std::string TableReader::location(const toml::node* node) const {
    if (!node && path_.empty()) return file_;  // the root table has no useful line
    const auto& source = node ? node->source() : table_.source();
    if (source.begin.line == 0) return file_;
    return fmt::format("{}:{}", file_, source.begin.line);
}

void TableReader::accept_only(std::initializer_list<std::string_view> keys) {
    for (std::string_view k : keys)
        if (std::find(known_.begin(), known_.end(), k) == known_.end()) known_.emplace_back(k);
    finish();
}

bool TableReader::has(std::string_view key) { return node(key) != nullptr; }

const toml::node* TableReader::node(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
    return table_.get(key);
}

void TableReader::fail_node(const toml::node* n, const std::string& key_path,
                            std::string_view expected, std::string_view found) const {
    throw InputError(
        fmt::format("{}: {}: expected {}, found {}", location(n), key_path, expected, found));
}

std::vector<double> TableReader::quantities_at(const toml::node& n, const std::string& key_path,
                                               Dimension d, std::size_t count) const {
    const toml::array& a = array_at(
        n, key_path, fmt::format("an array of {} values, each {}", count, expected_quantity(d, {})));
    if (a.size() != count)
        fail_node(&n, key_path,
                  fmt::format("an array of {} values, each {}", count, expected_quantity(d, {})),
                  describe_node(n));
    std::vector<double> values;
    for (std::size_t k = 0; k < count; ++k)
        values.push_back(to_quantity(*a.get(k), fmt::format("{}[{}]", key_path, k), d, {}));
    return values;
}

const toml::array& TableReader::array_at(const toml::node& n, const std::string& key_path,
                                         std::string_view expected) const {
    const auto* a = n.as_array();
    if (!a) fail_node(&n, key_path, expected, describe_node(n));
    return *a;
}

void TableReader::fail(std::string_view key, std::string_view expected,
                       std::string_view found) const {
    fail_node(table_.get(key), path_of(key), expected, found);
}

void TableReader::fail_missing(std::string_view key, std::string_view expected) const {
    throw InputError(
        fmt::format("{}: {}: missing; expected {}", location(nullptr), path_of(key), expected));
}

double TableReader::to_quantity(const toml::node& n, const std::string& key_path, Dimension d,
                                Bounds b) const {
    const std::string expected = expected_quantity(d, b);
    double value = 0.0;
    if (const auto* i = n.as_integer()) {
        value = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
        value = f->get();
    } else if (const auto* s = n.as_string()) {
        Quantity q;
        try {
            q = parse_quantity(s->get());
        } catch (const QuantitySyntaxError& e) {
            fail_node(&n, key_path, expected, fmt::format("\"{}\": {}", s->get(), e.what()));
        }
        if (q.dimension != d)
            fail_node(&n, key_path, expected,
                      fmt::format("\"{}\", which is {}", s->get(),
                                  q.dimension == dimension::none ? "a plain number"
                                                                 : describe(q.dimension)));
        value = q.value;
    } else {
        fail_node(&n, key_path, expected, describe_node(n));
    }
    if (!std::isfinite(value) || !b.contains(value))
        fail_node(&n, key_path, expected, describe_node(n));
    return value;
}

double TableReader::quantity(std::string_view key, Dimension d, Bounds b) {
    if (auto v = optional_quantity(key, d, b)) return *v;
    fail_missing(key, expected_quantity(d, b));
}

std::optional<double> TableReader::optional_quantity(std::string_view key, Dimension d, Bounds b) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return to_quantity(*n, path_of(key), d, b);
}

double TableReader::quantity_or(std::string_view key, Dimension d, double fallback, Bounds b) {
    return optional_quantity(key, d, b).value_or(fallback);
}

Vec3 TableReader::vector(std::string_view key, Dimension d) {
    if (auto v = optional_vector(key, d)) return *v;
    fail_missing(key, fmt::format("an array of 3 values, each {}", expected_quantity(d, {})));
}

std::optional<Vec3> TableReader::optional_vector(std::string_view key, Dimension d) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* a = n->as_array();
    if (!a || a->size() != 3)
        fail(key, fmt::format("an array of 3 values, each {}", expected_quantity(d, {})),
             describe_node(*n));
    Vec3 v;
    for (int axis = 0; axis < 3; ++axis)
        v[axis] = to_quantity(*a->get(axis), fmt::format("{}[{}]", path_of(key), axis), d, {});
    return v;
}

std::optional<std::array<bool, 3>> TableReader::optional_flags(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "an array of 3 booleans", describe_node(*n));
    std::array<bool, 3> flags{};
    for (int axis = 0; axis < 3; ++axis) {
        const auto* b = a->get(axis)->as_boolean();
        if (!b)
            fail_node(a->get(axis), fmt::format("{}[{}]", path_of(key), axis), "true or false",
                      describe_node(*a->get(axis)));
        flags[axis] = b->get();
    }
    return flags;
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    const auto* b = n->as_boolean();
    if (!b) fail(key, "true or false", describe_node(*n));
    return b->get();
}

std::string TableReader::string(std::string_view key) {
    if (auto s = optional_string(key)) return *s;
    fail_missing(key, "a string");
}

std::optional<std::string> TableReader::optional_string(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) fail(key, "a string", describe_node(*n));
    return s->get();
}

std::optional<long long> TableReader::optional_integer(std::string_view key, long long min,
                                                       long long max) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* i = n->as_integer();
    const std::string expected = max == std::numeric_limits<long long>::max()
                                     ? fmt::format("an integer >= {}", min)
                                     : fmt::format("an integer in [{}, {}]", min, max);
    if (!i || i->get() < min || i->get() > max) fail(key, expected, describe_node(*n));
    return i->get();
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* t = n->as_table();
    if (!t) fail(key, fmt::format("a table [{}]", path_of(key)), describe_node(*n));
    return TableReader(*t, file_, path_of(key));
}

TableReader TableReader::table(std::string_view key) {
    if (auto t = optional_table(key)) return *t;
    fail_missing(key, fmt::format("a table [{}]", path_of(key)));
}

std::vector<TableReader> TableReader::array_of_tables(std::string_view key) {
    std::vector<TableReader> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) fail(key, fmt::format("an array of tables [[{}]]", path_of(key)), describe_node(*n));
    for (std::size_t k = 0; k < a->size(); ++k) {
        const auto* t = a->get(k)->as_table();
        const std::string item = fmt::format("{}[{}]", path_of(key), k);
        if (!t)
            fail_node(a->get(k), item, fmt::format("a table [[{}]]", path_of(key)),
                      describe_node(*a->get(k)));
        out.emplace_back(*t, file_, item);
    }
    return out;
}

void TableReader::finish() const {
    for (const auto& [key, value] : table_) {
        const std::string_view name = key.str();
        if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
        const auto& source = key.source();
        const std::string where =
            source.begin.line ? fmt::format("{}:{}", file_, source.begin.line) : location(&value);
        const auto suggestion = closest_match(name, known_);
        std::string known_list;
        for (const auto& k : known_) known_list += (known_list.empty() ? "" : ", ") + k;
        throw InputError(fmt::format(
            "{}: {}: unknown key{}; the keys known here are {}", where, path_of(name),
            suggestion ? fmt::format(" (did you mean '{}'?)", *suggestion) : std::string(),
            known_list));
    }
}

}  // namespace grainlab::io
