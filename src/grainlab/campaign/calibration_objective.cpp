#include "grainlab/campaign/calibration_objective.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grainlab/campaign/results_table.hpp"

namespace grainlab::campaign {
namespace {

using json = nlohmann::ordered_json;

// Two columns of a stage's time series.
bool read_columns(const std::filesystem::path& csv, const std::string& x, const std::string& y,
                  std::vector<double>& xs, std::vector<double>& ys) {
    std::ifstream in(csv);
    std::string line;
    if (!std::getline(in, line)) return false;
    std::vector<std::string> header;
    for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
    const auto xi = std::find(header.begin(), header.end(), x) - header.begin();
    const auto yi = std::find(header.begin(), header.end(), y) - header.begin();
    if (xi == static_cast<long>(header.size()) || yi == static_cast<long>(header.size())) return false;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(line);
        if (static_cast<long>(cells.size()) <= std::max(xi, yi)) continue;
        xs.push_back(std::stod(cells[xi]));
        ys.push_back(std::stod(cells[yi]));
    }
    return xs.size() >= 2;
}

// The mean squared error of the run's curve at the laboratory points, in units of the
// largest laboratory |y|; the run's x must increase along its series (an axial strain).
double curve_error(const std::vector<double>& xs, const std::vector<double>& ys, const Target& t) {
    double scale = 0.0;
    for (double y : t.curve_y) scale = std::max(scale, std::abs(y));
    if (!(scale > 0.0)) scale = 1.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < t.curve_x.size(); ++i) {
        const double x = t.curve_x[i];
        const auto above = std::lower_bound(xs.begin(), xs.end(), x);
        double e = 1.0;
        if (above != xs.end() && above != xs.begin()) {
            const auto k = static_cast<std::size_t>(above - xs.begin());
            const double f = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
            e = (ys[k - 1] + f * (ys[k] - ys[k - 1]) - t.curve_y[i]) / scale;
        } else if (above == xs.begin() && x == xs.front()) {
            e = (ys.front() - t.curve_y[i]) / scale;
        }
        sum += e * e;
    }
    return sum / static_cast<double>(t.curve_x.size());
}

}  // namespace

Evaluation evaluate_run(const std::filesystem::path& run_dir, const std::vector<Target>& targets) {
    Evaluation e;
    std::ifstream in(run_dir / "summary.json");
    json summary;
    try {
        summary = json::parse(in);
    } catch (const std::exception&) {
        return e;
    }
    if (summary.value("status", "") != "complete") return e;
    const auto values = flatten_stages(summary);
    double objective = 0.0;
    for (const Target& t : targets) {
        if (t.is_curve()) {
            std::vector<double> xs, ys;
            if (!read_columns(run_dir / (t.stage + ".csv"), t.x, t.y, xs, ys)) return e;
            const double mse = curve_error(xs, ys, t);
            e.target_values.push_back(std::sqrt(mse));
            objective += t.weight * mse;
            continue;
        }
        const auto it = std::find_if(values.begin(), values.end(),
                                     [&](const auto& p) { return p.first == t.result; });
        if (it == values.end() || !it->second.is_number()) return e;
        const double y = it->second.get<double>();
        e.target_values.push_back(y);
        objective += t.weight * std::pow((y - t.value) / t.value, 2);
    }
    e.complete = true;
    e.objective = objective;
    return e;
}

}  // namespace grainlab::campaign
