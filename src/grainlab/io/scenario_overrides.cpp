#include "grainlab/io/scenario_overrides.hpp"

#include <fmt/format.h>

#include <cctype>
#include <string_view>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {
namespace {

// One step of a key path: a key, and the index into the array of tables it names, if any.
struct PathStep {
    std::string key;
    std::optional<std::size_t> index;
};

[[noreturn]] void fail(const ScenarioOverride& o, const std::string& file,
                       std::string_view expected, std::string_view found) {
    throw InputError(fmt::format("--set {}: {}: {}: expected {}, found {}", o.text(), file,
                                 o.key_path, expected, found));
}

std::vector<PathStep> split_key_path(const ScenarioOverride& o, const std::string& file) {
    std::vector<PathStep> steps;
    std::size_t start = 0;
    while (start <= o.key_path.size()) {
        const std::size_t dot = std::min(o.key_path.find('.', start), o.key_path.size());
        std::string part = o.key_path.substr(start, dot - start);
        PathStep step;
        if (const std::size_t open = part.find('['); open != std::string::npos) {
            const std::string digits = part.substr(open + 1, part.size() - open - 2);
            const bool numeric = !digits.empty() && part.back() == ']' &&
                                 digits.find_first_not_of("0123456789") == std::string::npos;
            // At most 9 digits: far beyond any array of a scenario, and no overflow.
            if (!numeric || digits.size() > 9)
                fail(o, file, "an index such as stages[1] (at most 9 digits)", "\"" + part + "\"");
            step.index = std::stoul(digits);
            part.resize(open);
        }
        if (part.empty())
            fail(o, file, "a dotted key path such as sample.gas.count", "an empty key");
        step.key = part;
        steps.push_back(step);
        start = dot + 1;
    }
    return steps;
}

// The value text as a TOML value, parsed as the right-hand side of `value = TEXT`.
toml::node_view<toml::node> parsed_value(const ScenarioOverride& o, const std::string& file,
                                         toml::table& holder) {
    try {
        holder = toml::parse("value = " + o.value);
    } catch (const toml::parse_error&) {
        fail(o, file, "a TOML value (300, 0.02, \"100 kPa\", [1, 2, 3], true)",
             "\"" + o.value + "\"");
    }
    return holder["value"];
}

}  // namespace

ScenarioOverride parse_override(const std::string& text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(
            fmt::format("--set {}: expected KEY=VALUE (such as "
                        "sample.gas.count=300), found no {}",
                        text, eq == 0 ? "key" : "'='"));
    return {text.substr(0, eq), text.substr(eq + 1)};
}

void apply_overrides(toml::table& document, const std::vector<ScenarioOverride>& overrides,
                     const std::string& file) {
    for (const ScenarioOverride& o : overrides) {
        const std::vector<PathStep> steps = split_key_path(o, file);
        if (steps.back().index) fail(o, file, "a value's key after the table", "a whole table");
        toml::table* table = &document;
        std::string walked;
        for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
            const PathStep& step = steps[k];
            walked += (walked.empty() ? "" : ".") + step.key;
            toml::node* node = table->get(step.key);
            if (step.index) {
                toml::array* array = node ? node->as_array() : nullptr;
                if (!array)
                    fail(o, file, fmt::format("an array of tables at {}", walked),
                         node ? describe_node(*node) : "none");
                walked += fmt::format("[{}]", *step.index);
                if (*step.index >= array->size())
                    fail(o, file, fmt::format("{} to exist", walked),
                         fmt::format("{} table{}", array->size(), array->size() == 1 ? "" : "s"));
                node = array->get(*step.index);
            }
            table = node ? node->as_table() : nullptr;
            if (!table)
                fail(o, file, fmt::format("a table at {}", walked),
                     node ? describe_node(*node) : "none");
        }
        toml::table holder;
        table->insert_or_assign(steps.back().key, *parsed_value(o, file, holder).node());
    }
}

}  // namespace grainlab::io
