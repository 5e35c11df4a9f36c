#pragma once
// DIR/results.csv of a campaign: one row per variant, in the design's order: id, every
// factor's level (as written), status, exit_status, error, then every scalar of that run's
// summary.json stages, flattened as <stage>.<key>[.<key>...] ("shear.results.phi_peak_deg",
// "shear.ledger.E_friction", "consolidate.energy_error_rel"; array items as key[i]). The
// columns are the union over the variants in order of first appearance, a run without a
// value leaves its cell empty. Built from the files, after the runs: the same campaign gives
// the same bytes whatever the number of jobs.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "grainlab/campaign/design.hpp"

namespace grainlab::campaign {

// A CSV field as RFC 4180 writes it: with a comma, a quote or a line break it is quoted, its
// quotes doubled (a level written as an array, ["160 mm", "180 mm"]).
std::string csv_field(const std::string& text);

// Every scalar of a summary's stages, flattened as <stage>.<key>[.<key>...] in order.
std::vector<std::pair<std::string, nlohmann::ordered_json>> flatten_stages(
    const nlohmann::ordered_json& summary);

// What became of one variant.
struct VariantOutcome {
    std::string status = "pending";  // complete, invalid, numerical_failure, interrupted,
                                     // killed, failed, pending
    int exit_status = -1;
    std::string error;
    nlohmann::ordered_json summary;  // the run's summary.json (null when none)
};

class ResultsTable {
  public:
    ResultsTable(const std::vector<Factor>& factors, const std::vector<Variant>& variants,
                 const std::vector<VariantOutcome>& outcomes);

    std::string csv() const;
    // The numeric value of `column` for variant v, when it completed and has one.
    std::optional<double> number(std::size_t v, const std::string& column) const;
    const std::vector<std::string>& result_columns() const { return columns_; }

  private:
    std::vector<std::string> head_;  // id, factors, status, exit_status, error
    std::vector<std::vector<std::string>> head_cells_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::pair<std::string, nlohmann::ordered_json>>> values_;
    std::vector<bool> complete_;
};

}  // namespace grainlab::campaign
