#include "grainlab/campaign/results_table.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace grainlab::campaign {
namespace {

using json = nlohmann::ordered_json;

void flatten(const json& value, const std::string& path,
             std::vector<std::pair<std::string, json>>& out) {
    if (value.is_object()) {
        for (const auto& [key, item] : value.items()) flatten(item, path + "." + key, out);
    } else if (value.is_array()) {
        for (std::size_t k = 0; k < value.size(); ++k)
            flatten(value[k], fmt::format("{}[{}]", path, k), out);
    } else if (!value.is_null()) {
        out.emplace_back(path, value);
    }
}

// One CSV line of `cells`.
void append_line(std::string& out, const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
        if (k > 0) out.push_back(',');
        out.append(csv_field(cells[k]));
    }
    out.push_back('\n');
}

std::string cell(const json& value) {
    return value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted.push_back('"');
        quoted.push_back(c);
    }
    quoted.push_back('"');
    return quoted;
}

std::vector<std::pair<std::string, json>> flatten_stages(const json& summary) {
    std::vector<std::pair<std::string, json>> values;
    if (summary.is_object() && summary.contains("stages"))
        for (const json& stage : summary.at("stages"))
            for (const auto& [key, item] : stage.items())
                if (key != "name") flatten(item, stage.value("name", "?") + "." + key, values);
    return values;
}

ResultsTable::ResultsTable(const std::vector<Factor>& factors, const std::vector<Variant>& variants,
                           const std::vector<VariantOutcome>& outcomes) {
    head_.push_back("id");
    for (const Factor& f : factors) head_.push_back(f.name);
    for (const char* c : {"status", "exit_status", "error"}) head_.push_back(c);
    for (std::size_t v = 0; v < variants.size(); ++v) {
        std::vector<std::string> cells{variants[v].id};
        cells.insert(cells.end(), variants[v].labels.begin(), variants[v].labels.end());
        const VariantOutcome& o = outcomes[v];
        cells.push_back(o.status);
        cells.push_back(o.exit_status >= 0 ? std::to_string(o.exit_status) : "");
        cells.push_back(o.error);
        head_cells_.push_back(cells);
        std::vector<std::pair<std::string, json>> values = flatten_stages(o.summary);
        for (const auto& [column, value] : values)
            if (std::find(columns_.begin(), columns_.end(), column) == columns_.end())
                columns_.push_back(column);
        values_.push_back(std::move(values));
        complete_.push_back(o.status == "complete");
    }
}

std::string ResultsTable::csv() const {
    std::vector<std::string> header = head_;
    header.insert(header.end(), columns_.begin(), columns_.end());
    std::string out;
    append_line(out, header);
    for (std::size_t v = 0; v < head_cells_.size(); ++v) {
        std::vector<std::string> cells = head_cells_[v];
        for (const std::string& column : columns_) {
            const auto it = std::find_if(values_[v].begin(), values_[v].end(),
                                         [&](const auto& p) { return p.first == column; });
            cells.push_back(it == values_[v].end() ? std::string() : cell(it->second));
        }
        append_line(out, cells);
    }
    return out;
}

std::optional<double> ResultsTable::number(std::size_t v, const std::string& column) const {
    if (!complete_[v]) return std::nullopt;
    for (const auto& [name, value] : values_[v])
        if (name == column && value.is_number()) return value.get<double>();
    return std::nullopt;
}

}  // namespace grainlab::campaign
