#include "grainlab/io/units.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace grainlab::io {
namespace {

// Every unit and prefix grainlab knows is a power of ten times an SI unit, so a quantity is
// the written number times 10^k; building "<number>e<k>" and reading it once gives the
// correctly rounded SI value ("0.2 mm" is exactly the double nearest 2e-4).
struct UnitSymbol {
    std::string_view symbol;
    int decimal_exponent;
    Dimension dimension;
};

constexpr std::array<UnitSymbol, 9> units{{
    {"m", 0, dimension::length},
    {"g", -3, dimension::mass},
    {"s", 0, dimension::time},
    {"N", 0, dimension::force},
    {"Pa", 0, dimension::pressure},
    {"J", 0, dimension::energy},
    {"Hz", 0, dimension::rate},
    {"rad", 0, dimension::none},
    {"bar", 5, dimension::pressure},
}};

struct Prefix {
    std::string_view symbol;
    int decimal_exponent;
};

constexpr std::array<Prefix, 10> prefixes{{
    {"G", 9},
    {"M", 6},
    {"k", 3},
    {"c", -2},
    {"m", -3},
    {"u", -6},
    {"\xC2\xB5", -6},  // U+00B5 micro sign
    {"\xCE\xBC", -6},  // U+03BC Greek mu
    {"n", -9},
    {"p", -12},
}};

const UnitSymbol* find_unit(std::string_view s) {
    for (const auto& u : units)
        if (u.symbol == s) return &u;
    return nullptr;
}

// Resolves "mm", "kPa", "kg": an exact unit first, so "m" and "Pa" are never read as prefixes.
bool resolve(std::string_view symbol, int& decimal_exponent, Dimension& dim) {
    if (const UnitSymbol* u = find_unit(symbol)) {
        decimal_exponent = u->decimal_exponent;
        dim = u->dimension;
        return true;
    }
    for (const auto& p : prefixes) {
        if (symbol.size() <= p.symbol.size() || symbol.substr(0, p.symbol.size()) != p.symbol)
            continue;
        if (const UnitSymbol* u = find_unit(symbol.substr(p.symbol.size()))) {
            decimal_exponent = p.decimal_exponent + u->decimal_exponent;
            dim = u->dimension;
            return true;
        }
    }
    return false;
}

bool is_symbol_char(unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c >= 0x80;
}

std::string_view trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

// Exponents are kept in int8: one beyond its range would wrap around (m^9 written 28 times
// with an m^5 would read as a length), so the sum is refused first.
void add(Dimension& total, const Dimension& d, int power) {
    auto sum = [](std::int8_t sum_so_far, int exponent, int times, const char* base) {
        const int v = sum_so_far + exponent * times;
        if (v < std::numeric_limits<std::int8_t>::min() ||
            v > std::numeric_limits<std::int8_t>::max())
            throw QuantitySyntaxError(
                fmt::format("the unit raises {} to a power beyond the range -128 to 127", base));
        return static_cast<std::int8_t>(v);
    };
    total.mass = sum(total.mass, d.mass, power, "kg");
    total.length = sum(total.length, d.length, power, "m");
    total.time = sum(total.time, d.time, power, "s");
}

// Reads the unit part after the number: returns its decimal exponent and dimension.
void parse_unit(std::string_view unit, int& decimal_exponent, Dimension& dim) {
    const std::string_view known =
        "known units: m, g, s, N, Pa, J, Hz, rad, bar with prefixes G M k c m u n p";
    std::size_t i = 0;
    bool divide_next = false;
    while (i < unit.size()) {
        const unsigned char c = static_cast<unsigned char>(unit[i]);
        if (c == ' ' || c == '\t' || c == '*') {
            ++i;
            continue;
        }
        if (c == '/') {
            if (divide_next) throw QuantitySyntaxError("two '/' in a row in the unit");
            divide_next = true;
            ++i;
            continue;
        }
        const std::size_t start = i;
        while (i < unit.size() && is_symbol_char(static_cast<unsigned char>(unit[i]))) ++i;
        const std::string_view symbol = unit.substr(start, i - start);
        if (symbol.empty())
            throw QuantitySyntaxError(
                fmt::format("unexpected character '{}' in the unit", unit[i]));
        int power = 1;
        const bool caret = i < unit.size() && unit[i] == '^';
        if (caret) ++i;
        const std::size_t exp_start = i;
        if (i < unit.size() && (unit[i] == '-' || unit[i] == '+')) ++i;
        while (i < unit.size() && unit[i] >= '0' && unit[i] <= '9') ++i;
        if (i > exp_start) {
            const std::string_view e = unit.substr(exp_start, i - exp_start);
            const char* first = e.data() + (e.front() == '+' ? 1 : 0);
            const auto r = std::from_chars(first, e.data() + e.size(), power);
            if (r.ec != std::errc() || r.ptr != e.data() + e.size() || power == 0 || power > 9 ||
                power < -9)
                throw QuantitySyntaxError(fmt::format("bad exponent '{}' after '{}'", e, symbol));
        } else if (caret) {
            throw QuantitySyntaxError(
                fmt::format("'^' after '{}' is not followed by an exponent", symbol));
        }
        int symbol_exponent = 0;
        Dimension symbol_dim;
        if (!resolve(symbol, symbol_exponent, symbol_dim))
            throw QuantitySyntaxError(fmt::format("unknown unit '{}' ({})", symbol, known));
        if (divide_next) power = -power;
        divide_next = false;
        decimal_exponent += symbol_exponent * power;
        add(dim, symbol_dim, power);
    }
    if (divide_next) throw QuantitySyntaxError("'/' is not followed by a unit");
}

}  // namespace

Quantity parse_quantity(std::string_view text) {
    const std::string_view s = trim(text);
    if (s.empty()) throw QuantitySyntaxError("empty text, expected a number with an optional unit");
    // The number: optional sign, digits, point, exponent. Read its extent by hand so that
    // "2e-7 s" and "1e-3m" split where a reader expects.
    std::size_t i = 0;
    if (s[i] == '+' || s[i] == '-') ++i;
    bool digits = false;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, digits = true;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, digits = true;
    }
    if (!digits) throw QuantitySyntaxError("expected a number first (as in \"0.2 mm\")");
    const std::string_view mantissa = s.substr(0, i);
    long long number_exponent = 0;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        const std::size_t exp_digits = j;
        while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j;
        if (j > exp_digits) {  // otherwise the 'e' starts a unit (and fails there)
            std::string_view e = s.substr(i + 1, j - i - 1);
            if (e.front() == '+') e.remove_prefix(1);
            const auto r = std::from_chars(e.data(), e.data() + e.size(), number_exponent);
            if (r.ec != std::errc() || number_exponent > 100000 || number_exponent < -100000)
                throw QuantitySyntaxError(fmt::format("bad exponent in '{}'", s));
            i = j;
        }
    }
    int decimal_exponent = 0;
    Quantity q;
    parse_unit(s.substr(i), decimal_exponent, q.dimension);

    const std::string normalised =
        fmt::format("{}e{}", mantissa.front() == '+' ? mantissa.substr(1) : mantissa,
                    number_exponent + decimal_exponent);
    const auto r =
        std::from_chars(normalised.data(), normalised.data() + normalised.size(), q.value);
    if (r.ec != std::errc() || !std::isfinite(q.value))
        throw QuantitySyntaxError(fmt::format("'{}' is out of the range of a double", s));
    return q;
}

std::string si_unit(Dimension d) {
    // "kg m2/s2", "kg/m3", "1/s": each negative power as one "/factor".
    fmt::memory_buffer numerator, denominator;
    const std::pair<const char*, int> parts[] = {{"kg", d.mass}, {"m", d.length}, {"s", d.time}};
    for (const auto& [symbol, power] : parts) {
        if (power == 0) continue;
        const int p = std::abs(power);
        const std::string exponent = p == 1 ? std::string() : std::to_string(p);
        if (power > 0)
            fmt::format_to(std::back_inserter(numerator), "{}{}{}", numerator.size() ? " " : "",
                           symbol, exponent);
        else
            fmt::format_to(std::back_inserter(denominator), "/{}{}", symbol, exponent);
    }
    if (numerator.size() == 0 && denominator.size() != 0) numerator.push_back('1');
    return fmt::to_string(numerator) + fmt::to_string(denominator);
}

std::string describe(Dimension d) {
    struct Named {
        Dimension d;
        const char* text;
    };
    static constexpr Named named[] = {
        {dimension::none, "a plain number"},
        {dimension::length, "a length (m)"},
        {dimension::time, "a time (s)"},
        {dimension::mass, "a mass (kg)"},
        {dimension::speed, "a speed (m/s)"},
        {dimension::acceleration, "an acceleration (m/s2)"},
        {dimension::rate, "a rate (1/s)"},
        {dimension::pressure, "a pressure (Pa)"},
        {dimension::density, "a density (kg/m3)"},
        {dimension::stiffness, "a stiffness (N/m)"},
        {dimension::force, "a force (N)"},
        {dimension::energy, "an energy (J)"},
    };
    for (const auto& n : named)
        if (n.d == d) return n.text;
    return fmt::format("a quantity in {}", si_unit(d));
}

}  // namespace grainlab::io
