#include "grainlab/io/key_locations.hpp"

#include <fmt/format.h>

namespace grainlab::io {

KeyLocations::KeyLocations(const toml::table& document, std::string file)
    : file_(std::move(file)) {
    visit(document, "");
}

void KeyLocations::visit(const toml::node& node, const std::string& path) {
    if (!path.empty() && node.source().begin.line > 0) lines_[path] = node.source().begin.line;
    if (const auto* table = node.as_table()) {
        for (const auto& [key, value] : *table)
            visit(value, path.empty() ? std::string(key.str()) : path + "." + std::string(key.str()));
    } else if (const auto* array = node.as_array()) {
        for (std::size_t k = 0; k < array->size(); ++k)
            visit(*array->get(k), fmt::format("{}[{}]", path, k));
    }
}

std::string KeyLocations::where(std::string_view key_path) const {
    for (std::string_view path = key_path; !path.empty();) {
        if (const auto it = lines_.find(path); it != lines_.end())
            return fmt::format("{}:{}", file_, it->second);
        const auto cut = path.find_last_of(".[");
        path = path.substr(0, cut == std::string_view::npos ? 0 : cut);
    }
    return file_;
}

}  // namespace grainlab::io
