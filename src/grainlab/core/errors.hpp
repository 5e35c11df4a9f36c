#pragma once
// The two failure kinds users see: bad input (exit status 2) and numerical failure (exit 3).
#include <stdexcept>
#include <string>

namespace grainlab {

// Invalid input. The message names the file, the key path (or CSV line), what was expected
// and what was found.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The simulation itself failed (NaN, runaway overlap): the message says what and when.
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int exit_input_error = 2;
inline constexpr int exit_numerical_error = 3;

}  // namespace grainlab
