#pragma once
// Reader of a scenario's [sample]: a particle CSV, a saved state or a random gas (see
// examples/README.md).
#include <filesystem>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "grainlab/contact/material.hpp"
#include "grainlab/core/vec3.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// `file`: the scenario (sample files are relative to its folder); `default_region`: where a
// gas without region_min and region_max goes (the periodic box, the pluviation hopper).
std::variant<CsvSample, GasSample, StateSample> read_sample(
    TableReader t, const std::filesystem::path& file,
    const std::optional<std::pair<Vec3, Vec3>>& default_region,
    const std::vector<contact::Material>& materials);

}  // namespace grainlab::io
