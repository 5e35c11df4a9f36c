#pragma once
// TOML document -> JSON, for the scenario echo in summary.json. Strings stay as written
// ("500 kPa"), so the echo is what the user wrote, not the converted values.
#include <toml++/toml.h>

#include <nlohmann/json.hpp>

namespace grainlab::io {

nlohmann::json to_json(const toml::node& node);

}  // namespace grainlab::io
