#pragma once
// Physical quantities in scenario files: a plain number (SI) or a string with a unit, such
// as "500 kPa", "0.2 mm", "2650 kg/m3", "9.81 m/s2", "1 /s". Values are converted to SI once,
// here, and carry their dimension so a key can refuse a length where it expects a time.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace grainlab::io {

// Exponents of mass, length and time (kg, m, s); angles (rad) are dimensionless.
struct Dimension {
    std::int8_t mass = 0, length = 0, time = 0;
    friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
};

namespace dimension {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension mass{1, 0, 0};
inline constexpr Dimension speed{0, 1, -1};
inline constexpr Dimension acceleration{0, 1, -2};
inline constexpr Dimension rate{0, 0, -1};  // 1/s, also rad/s
inline constexpr Dimension pressure{1, -1, -2};
inline constexpr Dimension density{1, -3, 0};
inline constexpr Dimension stiffness{1, 0, -2};  // N/m
inline constexpr Dimension force{1, 1, -2};
inline constexpr Dimension energy{1, 2, -2};
}  // namespace dimension

struct Quantity {
    double value = 0.0;  // SI
    Dimension dimension;
};

// The text cannot be read as a quantity; what() says why (e.g. "unknown unit 'kPaa'").
class QuantitySyntaxError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// Parses "<number> [unit]". Units: m, g, s, N, Pa, J, Hz, rad, bar with the prefixes
// G M k c m u (or µ) n p; factors separated by spaces or '*', a '/' divides by the factor
// after it, exponents follow the symbol ("m3", "s^-2"). A bare number is dimensionless.
Quantity parse_quantity(std::string_view text);

// "a pressure (Pa)", "a length (m)", ..., for messages; unnamed dimensions in SI base units.
std::string describe(Dimension d);

// The SI unit of a dimension, e.g. "kg/m3", "m/s2", "" for dimensionless.
std::string si_unit(Dimension d);

}  // namespace grainlab::io
