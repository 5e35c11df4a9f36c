#pragma once
// The objective a calibration minimises, from one run's folder (docs/campaigns.md):
//   J = sum_results w ((y - t) / t)^2 + sum_curves w mean_i ((y(x_i) - y_i) / max_i |y_i|)^2
// y the run's result (a results.csv column of its summary) against the target t, y(x) its
// stage series interpolated linearly at each laboratory point x_i in the target's range; a
// point beyond the strain the run reached counts as an error of 1 (the whole scale). A run
// that did not complete, or lacks a result, scores failed_objective.
#include <filesystem>
#include <vector>

#include "grainlab/campaign/calibration_file.hpp"

namespace grainlab::campaign {

inline constexpr double failed_objective = 1e3;

struct Evaluation {
    bool complete = false;
    double objective = failed_objective;
    std::vector<double> target_values;  // per target: the result, or the curve's RMS error
};

Evaluation evaluate_run(const std::filesystem::path& run_dir, const std::vector<Target>& targets);

}  // namespace grainlab::campaign
