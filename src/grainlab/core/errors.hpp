#pragma once
// The failure kinds users see: bad input (exit status 2), numerical failure (exit 3) and an
// output that could not be written (exit 74, EX_IOERR of sysexits.h).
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

// An output file could not be written (a full disk, a folder gone, an I/O error): the
// message names the file and gives the system's reason ("No space left on device").
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int exit_input_error = 2;
inline constexpr int exit_numerical_error = 3;
inline constexpr int exit_output_error = 74;

}  // namespace grainlab
