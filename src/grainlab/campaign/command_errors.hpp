#pragma once
// The exit status of a campaign or calibration command from what its body threw: an input
// error (the campaign file, its scenario, its folder) is exit 2, anything else an output or
// system failure, exit 74; the message goes to `log` as grainlab's other errors do.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "grainlab/core/errors.hpp"

namespace grainlab::campaign {

template <class Body>
int exit_status_of(std::ostream& log, Body&& body) {
    try {
        return body();
    } catch (const InputError& e) {
        fmt::print(log, "grainlab: error: {}\n", e.what());
        return exit_input_error;
    } catch (const std::exception& e) {
        fmt::print(log, "grainlab: error: {}\n", e.what());
        return exit_output_error;
    }
}

}  // namespace grainlab::campaign
