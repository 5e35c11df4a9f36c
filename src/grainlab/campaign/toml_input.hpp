#pragma once
// What the campaign and calibration files read alike: the file itself, and a continuous
// range of a scenario value (range = [low, high], numbers or quantities with one unit, and
// scale = "linear" | "log").
#include <toml++/toml.h>

#include <filesystem>
#include <string>

#include "grainlab/io/toml_reader.hpp"

namespace grainlab::campaign {

// Throws InputError naming the file (not a file, malformed TOML with its line and column).
toml::table read_toml_file(const std::filesystem::path& file, const std::string& what);

// The table's "scenario": the base scenario, relative to `file` (the campaign or calibration
// file, `what` names it); InputError unless it is an existing file.
std::filesystem::path read_scenario_path(io::TableReader& t, const std::filesystem::path& file,
                                         const std::string& what);

struct ValueRange {
    double low = 0.0, high = 0.0;  // SI
    std::string unit;              // SI unit, empty for bare numbers
    bool log_scale = false;
};

// The table's "range" and "scale"; InputError when they are not [low < high] in one
// dimension, or a log scale does not have positive bounds.
ValueRange read_range(io::TableReader& t);

// The value as TOML text for --set: the shortest number that reads back to the same double,
// quoted with its unit when the range had one ("\"2.5e6 N/m\"").
std::string value_text(double value, const std::string& unit);

}  // namespace grainlab::campaign
