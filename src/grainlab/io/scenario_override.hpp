#pragma once
// Values set on the command line over those of the scenario file:
//   grainlab run SCENARIO.toml -o OUT --set sample.gas.count=300 --set stages[2].steps=1000
// Each KEY=VALUE replaces (or adds) the value at that key path of the TOML document before
// it is read, so it is validated as if the file said it, and the summary's scenario echo
// shows what ran. KEY is a dotted key path as the error messages write it, with [n] for the
// n-th table of an array ("stages[1].stop.axial_strain"); VALUE is a TOML value
// (300, 0.02, "100 kPa", [1, 2, 3], true). The tables on the way must exist.
#include <string>

namespace grainlab::io {

struct ScenarioOverride {
    std::string key_path;  // "sample.gas.count"
    std::string value;     // "300", as given
    std::string text() const { return key_path + "=" + value; }
};

// "KEY=VALUE" -> the override; InputError (exit 2) for text without '=' or an empty key.
ScenarioOverride parse_override(const std::string& text);

}  // namespace grainlab::io
