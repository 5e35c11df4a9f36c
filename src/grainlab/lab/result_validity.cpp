#include "grainlab/lab/result_validity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/engine/axial_direction.hpp"

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;

// Why the stage's largest stress ratio is not a peak, or nothing when it is one.
std::optional<std::string> missing_peak(const io::Stage& stage, const json& results,
                                        std::span<const io::SeriesRow> rows) {
    const std::string stopped_by = results.value("stopped_by", "");
    if (!stopped_by.empty() && stopped_by != "steps") return std::nullopt;  // its own criterion
    const double sense = stage.loading && stage.loading->extension ? -1.0 : 1.0;
    std::vector<double> eta;
    for (const io::SeriesRow& row : rows) {
        const engine::Observation& o = row.observation;
        const double p = analysis::mean_stress(o.stress, o.planar);
        eta.push_back(p > 0.0 ? sense * (axial_stress(o) - lateral_stress(o)) / p : 0.0);
    }
    if (eta.empty()) return "no rows";
    const auto peak = std::max_element(eta.begin(), eta.end());
    const double lowest_after = *std::min_element(peak, eta.end());
    const double drop = *peak > 0.0 ? (*peak - lowest_after) / *peak : 0.0;
    if (drop >= peak_confirmation_drop) return std::nullopt;
    const double strain = results.value("axial_strain", 0.0);
    const std::string end =
        stopped_by == "steps"
            ? fmt::format("the stage ended by its step limit at an axial strain of {:.3g} %",
                          100.0 * strain)
            : "the stage has no stop criterion";
    return fmt::format("no peak: eta fell by {:.2g} % after its largest value (a peak needs "
                       "{:.2g} %), and {}",
                       100.0 * drop, 100.0 * peak_confirmation_drop, end);
}

std::string stop_criterion(const io::StopCriteria& stop) {
    std::vector<std::string> named;
    if (stop.axial_strain) named.push_back(fmt::format("axial_strain = {:.4g}", *stop.axial_strain));
    if (stop.peak_drop) named.push_back(fmt::format("peak_drop = {:.4g}", *stop.peak_drop));
    if (stop.steady_state) named.push_back("steady_state");
    return fmt::format("{}", fmt::join(named, " or "));
}

bool has_stop_criterion(const io::StopCriteria& stop) {
    return stop.axial_strain || stop.peak_drop || stop.steady_state;
}

}  // namespace

std::vector<std::string> ResultValidity::warnings(const std::string& stage) const {
    std::vector<std::string> lines;
    if (!converged) lines.push_back(fmt::format("stage '{}' did not converge: {}", stage, convergence));
    for (const auto& [key, verdict] : validity.items())
        if (verdict != "valid")
            lines.push_back(fmt::format("stage '{}': {} is {}", stage, key, verdict.get<std::string>()));
    return lines;
}

ResultValidity result_validity(const io::Stage& stage, const json& results,
                               std::span<const io::SeriesRow> rows) {
    ResultValidity v;
    const std::string stopped_by = results.value("stopped_by", "");
    if (stopped_by == "steps" && has_stop_criterion(stage.stop)) {
        v.converged = false;
        v.convergence = fmt::format(
            "stopped by its step limit ({} steps) at an axial strain of {:.3g} %, before its "
            "stop criterion ({}); allow more steps or a faster loading",
            results.value("protocol_steps", 0LL), 100.0 * results.value("axial_strain", 0.0),
            stop_criterion(stage.stop));
    }
    if (results.contains("growth_shortfall")) {
        v.converged = false;
        v.convergence = fmt::format(
            "the growth ended before its factor: the radii fell short of their targets by up to "
            "{:.3g} %; allow more steps or a higher rate",
            100.0 * results["growth_shortfall"].get<double>());
    }
    const auto peak = missing_peak(stage, results, rows);
    for (const char* key : {"q_peak_Pa", "axial_strain_at_peak", "phi_peak_deg",
                            "psi_dilatancy_deg", "dilation_rate_at_peak", "dilation_rate_max",
                            "E50_Pa", "nu50"}) {
        if (!results.contains(key)) continue;
        v.validity[key] = peak ? "not valid: " + *peak : "valid";
    }
    if (results.contains("nu50") && v.validity["nu50"] == "valid") {
        const double nu = results["nu50"].get<double>();
        // An isotropic elastic solid has nu < 1/2, in the plane nu < 1 (its bulk modulus
        // E / (3 (1 - 2 nu)), in 2D E / (2 (1 - nu)), positive).
        const double bound = !rows.empty() && rows.front().observation.planar ? 1.0 : 0.5;
        if (!(nu >= 0.0 && nu <= bound))
            v.validity["nu50"] = fmt::format(
                "not valid: {:.3g} lies outside [0, {}], so the radial strain at half the peak "
                "is not an elastic response",
                nu, bound);
    }
    return v;
}

void add_validity(json& results, const ResultValidity& v) {
    if (!v.validity.empty()) results["validity"] = v.validity;
    results["converged"] = v.converged;
    if (!v.converged) results["convergence"] = v.convergence;
}

}  // namespace grainlab::lab
