#include "grainlab/campaign/campaign_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "grainlab/campaign/orthogonal_arrays.hpp"
#include "grainlab/campaign/toml_input.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::campaign {
namespace {

// A value as TOML text, for --set ("\"100 kPa\"", "0.3", "[1, 2]"); a float in its shortest
// form that reads back to the same double, and still a float ("2.0", not "2").
std::string toml_text(const toml::node& n) {
    if (const auto* f = n.as_floating_point()) {
        std::string text = fmt::format("{}", f->get());
        if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
        return text;
    }
    std::ostringstream out;
    n.visit([&](const auto& value) { out << value; });
    return out.str();
}

// How results.csv shows a value: a string without its quotes, anything else as TOML.
std::string label_of(const toml::node& n) {
    if (const auto* s = n.as_string()) return s->get();
    return toml_text(n);
}

Level read_level(io::TableReader& f, const std::string& key, const toml::node& n,
                 const std::string& path) {
    Level level;
    if (const auto* t = n.as_table()) {
        std::vector<std::string> labels;
        for (const auto& [k, value] : *t) {
            level.sets.push_back({std::string(k.str()), toml_text(value)});
            labels.push_back(label_of(value));
        }
        if (level.sets.empty()) f.fail("levels", "a level that sets at least one key", path + ": {}");
        level.label = fmt::format("{}", fmt::join(labels, " / "));
        return level;
    }
    if (key.empty())
        f.fail_missing("key", "the key path the levels set (or levels that are tables of key paths)");
    level.sets.push_back({key, toml_text(n)});
    level.label = label_of(n);
    return level;
}

Factor read_factor(io::TableReader& f, DesignKind kind) {
    f.accept_only({"name", "key", "levels", "range", "scale"});
    Factor factor;
    factor.name = f.string("name");
    factor.key = f.optional_string("key").value_or("");
    if (kind == DesignKind::latin_hypercube) {
        if (factor.key.empty()) f.fail_missing("key", "the key path the range sets");
        const ValueRange range = read_range(f);
        factor.low = range.low;
        factor.high = range.high;
        factor.unit = range.unit;
        factor.log_scale = range.log_scale;
        return factor;
    }
    const toml::node* n = f.node("levels");
    const auto* levels = n ? n->as_array() : nullptr;
    if (!levels || levels->size() < 2)
        f.fail("levels", "an array of at least 2 levels", n ? io::describe_node(*n) : "none");
    for (std::size_t k = 0; k < levels->size(); ++k)
        factor.levels.push_back(read_level(f, factor.key, *levels->get(k),
                                           fmt::format("{}[{}]", f.path_of("levels"), k)));
    return factor;
}

DesignKind design_kind(io::TableReader& c) {
    const std::string name = c.string("design");
    for (DesignKind k : {DesignKind::taguchi, DesignKind::full_factorial,
                         DesignKind::latin_hypercube, DesignKind::table})
        if (name == design_name(k)) return k;
    c.fail("design", "\"taguchi\", \"full_factorial\", \"latin_hypercube\" or \"table\"",
           fmt::format("\"{}\"", name));
}

std::vector<std::vector<int>> table_rows(io::TableReader& c) {
    const toml::node* n = c.node("rows");
    const auto* rows = n ? n->as_array() : nullptr;
    if (!rows || rows->empty())
        c.fail("rows", "an array of rows of 1-based level numbers (design = \"table\")",
               n ? io::describe_node(*n) : "none");
    std::vector<std::vector<int>> out;
    for (std::size_t r = 0; r < rows->size(); ++r) {
        const auto* row = rows->get(r)->as_array();
        if (!row) c.fail("rows", "rows that are arrays of level numbers", io::describe_node(*rows->get(r)));
        std::vector<int> levels;
        for (std::size_t k = 0; k < row->size(); ++k) {
            const auto* i = row->get(k)->as_integer();
            if (!i) c.fail("rows", fmt::format("integers in rows[{}]", r), io::describe_node(*row->get(k)));
            levels.push_back(static_cast<int>(i->get()) - 1);
        }
        out.push_back(levels);
    }
    return out;
}

}  // namespace

CampaignFile read_campaign(const std::filesystem::path& file) {
    toml::table document = read_toml_file(file, "campaign file");
    io::TableReader root(document, file.string(), "");
    root.accept_only({"campaign", "factors", "analysis", "slurm"});
    CampaignFile cf;
    cf.file = file;
    io::TableReader c = root.table("campaign");
    c.accept_only({"scenario", "design", "array", "rows", "samples", "seed", "threads"});
    cf.scenario = read_scenario_path(c, file, "campaign");
    cf.design.kind = design_kind(c);
    cf.threads = static_cast<int>(c.optional_integer("threads", 1, 1024).value_or(1));
    if (cf.design.kind == DesignKind::taguchi) {
        cf.design.array = c.optional_string("array").value_or("");
        const auto& names = orthogonal_array_names();
        if (!cf.design.array.empty() &&
            std::find(names.begin(), names.end(), cf.design.array) == names.end())
            c.fail("array", fmt::format("one of {}", fmt::join(names, ", ")),
                   fmt::format("\"{}\"", cf.design.array));
    }
    if (cf.design.kind == DesignKind::table) cf.design.rows = table_rows(c);
    if (cf.design.kind == DesignKind::latin_hypercube) {
        const auto samples = c.optional_integer("samples", 2, 100000);
        if (!samples) c.fail_missing("samples", "the number of variants (an integer >= 2)");
        cf.design.samples = static_cast<std::size_t>(*samples);
        cf.design.seed = static_cast<std::uint64_t>(c.optional_integer("seed", 0).value_or(1));
    }
    c.finish();
    for (auto& f : root.array_of_tables("factors")) {
        cf.factors.push_back(read_factor(f, cf.design.kind));
        f.finish();
    }
    if (cf.factors.empty()) root.fail_missing("factors", "at least one [[factors]] table");
    if (auto a = root.optional_table("analysis")) {
        a->accept_only({"responses", "signal_to_noise"});
        if (const toml::node* r = a->node("responses")) {
            const auto* list = r->as_array();
            if (!list) a->fail("responses", "an array of results.csv column names", io::describe_node(*r));
            for (const auto& item : *list) {
                if (!item.is_string())
                    a->fail("responses", "column names (strings)", io::describe_node(item));
                cf.responses.push_back(*item.value<std::string>());
            }
        }
        cf.signal_to_noise = a->optional_string("signal_to_noise").value_or("larger");
        if (cf.signal_to_noise != "larger" && cf.signal_to_noise != "smaller" &&
            cf.signal_to_noise != "nominal")
            a->fail("signal_to_noise", "\"larger\", \"smaller\" or \"nominal\"",
                    fmt::format("\"{}\"", cf.signal_to_noise));
        a->finish();
    }
    if (auto sl = root.optional_table("slurm")) {
        sl->accept_only({"partition", "time", "memory", "options"});
        // Each value becomes an #SBATCH line of the array script: one line, no spaces.
        auto one_word = [&](const char* key) -> std::optional<std::string> {
            const auto text = sl->optional_string(key);
            if (text && (text->empty() || text->find_first_of(" \t\n\r") != std::string::npos))
                sl->fail(key, "one word (an sbatch value)", fmt::format("\"{}\"", *text));
            return text;
        };
        cf.slurm.partition = one_word("partition");
        cf.slurm.time = one_word("time");
        cf.slurm.memory = one_word("memory");
        if (const toml::node* o = sl->node("options")) {
            const auto* list = o->as_array();
            if (!list)
                sl->fail("options", "an array of sbatch options (strings)", io::describe_node(*o));
            for (const auto& item : *list) {
                const auto text = item.value<std::string>();
                if (!text || text->rfind("--", 0) != 0 || text->find('\n') != std::string::npos)
                    sl->fail("options", "sbatch options of one line, each starting with --",
                             io::describe_node(item));
                cf.slurm.options.push_back(*text);
            }
        }
        sl->finish();
    }
    root.finish();
    return cf;
}

}  // namespace grainlab::campaign
