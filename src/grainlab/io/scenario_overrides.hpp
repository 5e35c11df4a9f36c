#pragma once
// Applying --set KEY=VALUE overrides (io/scenario_override.hpp) to a scenario's TOML document.
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "grainlab/io/scenario_override.hpp"

namespace grainlab::io {

// Applies each override in turn to `document` (read from `file`); InputError naming the
// option, the file, the key path, what was expected and what was found when a table on the
// way is missing or the value is not TOML.
void apply_overrides(toml::table& document, const std::vector<ScenarioOverride>& overrides,
                     const std::string& file);

}  // namespace grainlab::io
