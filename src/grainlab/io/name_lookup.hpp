#pragma once
// Names a scenario refers to by (a material, a law): the lookup and the error that lists the
// names one may use, with the closest one (io/did_you_mean.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// Fails with the names one may use (and the closest one) when `name` is not among them.
[[noreturn]] void fail_name(const TableReader& t, std::string_view key, const std::string& name,
                            const std::vector<std::string>& names, std::string_view what);

std::vector<std::string> material_names(const std::vector<contact::Material>& materials);

// The index of the material named by key `key`, or an error naming the materials.
contact::MaterialIndex material_index(TableReader& t, std::string_view key,
                                      const std::vector<contact::Material>& materials);

}  // namespace grainlab::io
