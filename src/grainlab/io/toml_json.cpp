#include "grainlab/io/toml_json.hpp"

#include <cmath>
#include <sstream>

namespace grainlab::io {

nlohmann::json to_json(const toml::node& node) {
    if (const auto* t = node.as_table()) {
        nlohmann::json out = nlohmann::json::object();
        for (const auto& [key, value] : *t) out[std::string(key.str())] = to_json(value);
        return out;
    }
    if (const auto* a = node.as_array()) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& value : *a) out.push_back(to_json(value));
        return out;
    }
    if (const auto* s = node.as_string()) return s->get();
    if (const auto* i = node.as_integer()) return i->get();
    if (const auto* b = node.as_boolean()) return b->get();
    if (const auto* f = node.as_floating_point()) {
        // JSON has no inf or nan; keep them readable rather than turning them into null.
        if (!std::isfinite(f->get()))
            return std::isnan(f->get()) ? "nan" : (f->get() > 0 ? "inf" : "-inf");
        return f->get();
    }
    std::ostringstream text;  // dates and times, as TOML writes them
    node.visit([&](const auto& v) { text << v; });
    return text.str();
}

}  // namespace grainlab::io
