#include "grainlab/io/name_lookup.hpp"

#include <fmt/format.h>

#include "grainlab/io/did_you_mean.hpp"

namespace grainlab::io {

// Fails with the names one may use (and the closest one) when `name` is not among them.
[[noreturn]] void fail_name(const TableReader& t, std::string_view key, const std::string& name,
                            const std::vector<std::string>& names, std::string_view what) {
    std::string list;
    for (const auto& n : names) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", n);
    const auto guess = closest_match(name, names);
    t.fail(
        key, fmt::format("{} ({})", what, list),
        fmt::format("\"{}\"{}", name, guess ? fmt::format("; did you mean \"{}\"?", *guess) : ""));
}

std::vector<std::string> material_names(const std::vector<contact::Material>& materials) {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    return names;
}

contact::MaterialIndex material_index(TableReader& t, std::string_view key,
                                      const std::vector<contact::Material>& materials) {
    const std::string name = t.string(key);
    for (std::size_t k = 0; k < materials.size(); ++k)
        if (materials[k].name == name) return static_cast<contact::MaterialIndex>(k);
    fail_name(t, key, name, material_names(materials), "the name of a [[materials]] entry");
}

}  // namespace grainlab::io
