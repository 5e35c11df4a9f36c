#include "grainlab/campaign/main_effects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grainlab::campaign {
namespace {

constexpr double undefined = std::numeric_limits<double>::quiet_NaN();

double run_signal_to_noise(double y, SignalToNoise kind) {
    if (kind == SignalToNoise::larger) return y != 0.0 ? -10.0 * std::log10(1.0 / (y * y)) : undefined;
    return -10.0 * std::log10(y * y);  // smaller the better (-inf dB would be y = 0: perfect)
}

double nominal_signal_to_noise(const std::vector<double>& y) {
    if (y.size() < 2) return undefined;
    double mean = 0.0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(y.size());
    double s2 = 0.0;
    for (double v : y) s2 += (v - mean) * (v - mean);
    s2 /= static_cast<double>(y.size() - 1);
    return s2 > 0.0 ? 10.0 * std::log10(mean * mean / s2) : undefined;
}

}  // namespace

ResponseAnalysis analyse_response(const std::string& response,
                                  const std::vector<std::optional<double>>& values,
                                  const std::vector<Variant>& variants,
                                  const std::vector<Factor>& factors, SignalToNoise kind) {
    ResponseAnalysis a;
    a.response = response;
    for (const auto& v : values)
        if (v) {
            a.mean += *v;
            ++a.runs;
        }
    if (a.runs == 0) return a;
    a.mean /= static_cast<double>(a.runs);
    for (const auto& v : values)
        if (v) a.total_sum_of_squares += (*v - a.mean) * (*v - a.mean);
    double explained = 0.0;
    for (std::size_t f = 0; f < factors.size(); ++f) {
        FactorEffect effect;
        effect.factor = factors[f].name;
        double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
        for (std::size_t l = 0; l < factors[f].levels.size(); ++l) {
            LevelEffect level;
            level.label = factors[f].levels[l].label;
            std::vector<double> at_level;
            double sn = 0.0;
            for (std::size_t v = 0; v < variants.size(); ++v)
                if (values[v] && variants[v].levels[f] == static_cast<int>(l)) {
                    at_level.push_back(*values[v]);
                    sn += run_signal_to_noise(*values[v], kind);
                }
            level.runs = at_level.size();
            if (level.runs > 0) {
                for (double y : at_level) level.mean += y;
                level.mean /= static_cast<double>(level.runs);
                level.signal_to_noise_db = kind == SignalToNoise::nominal
                                               ? nominal_signal_to_noise(at_level)
                                               : sn / static_cast<double>(level.runs);
                effect.sum_of_squares += static_cast<double>(level.runs) *
                                         (level.mean - a.mean) * (level.mean - a.mean);
                lowest = std::min(lowest, level.mean);
                highest = std::max(highest, level.mean);
            } else {
                level.mean = level.signal_to_noise_db = undefined;
            }
            effect.levels.push_back(level);
        }
        effect.range = highest - lowest;
        effect.contribution_percent = a.total_sum_of_squares > 0.0
                                          ? 100.0 * effect.sum_of_squares / a.total_sum_of_squares
                                          : 0.0;
        explained += effect.sum_of_squares;
        a.factors.push_back(effect);
    }
    a.error_percent = a.total_sum_of_squares > 0.0
                          ? 100.0 * std::max(0.0, a.total_sum_of_squares - explained) /
                                a.total_sum_of_squares
                          : 0.0;
    return a;
}

}  // namespace grainlab::campaign
