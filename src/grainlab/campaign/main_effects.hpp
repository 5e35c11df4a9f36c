#pragma once
// The analysis of a discrete design (docs/campaigns.md, with the formulas' sources): for a
// response y (a column of results.csv) over the variants that completed,
//   main effect of factor f at level l   m_fl = mean of y over the runs at level l
//   signal-to-noise ratio (dB), per run then averaged over the level's runs (Phadke 1989,
//   ch. 5): larger-the-better  -10 log10(1 / y^2), smaller-the-better  -10 log10(y^2);
//   nominal-the-best, over the level's runs  10 log10(mean^2 / s^2)
//   ANOVA sums of squares (Montgomery, "Design and Analysis of Experiments", 2017, ch. 5):
//   SS_f = sum_l n_l (m_fl - m)^2, SS_T = sum_i (y_i - m)^2, the contribution
//   100 SS_f / SS_T in percent and the error 100 (SS_T - sum_f SS_f) / SS_T.
#include <optional>
#include <string>
#include <vector>

#include "grainlab/campaign/design.hpp"

namespace grainlab::campaign {

enum class SignalToNoise { larger, smaller, nominal };

struct LevelEffect {
    std::string label;
    std::size_t runs = 0;
    double mean = 0.0;
    double signal_to_noise_db = 0.0;  // NaN where undefined (nominal with one run, y = 0)
};

struct FactorEffect {
    std::string factor;
    std::vector<LevelEffect> levels;
    double range = 0.0;           // largest minus smallest level mean (Taguchi's delta)
    double sum_of_squares = 0.0;  // SS_f
    double contribution_percent = 0.0;
};

struct ResponseAnalysis {
    std::string response;
    std::size_t runs = 0;  // variants with a value
    double mean = 0.0;
    double total_sum_of_squares = 0.0;
    double error_percent = 0.0;
    std::vector<FactorEffect> factors;
};

// `values[v]`: the response of variant v, when it completed and has it.
ResponseAnalysis analyse_response(const std::string& response,
                                  const std::vector<std::optional<double>>& values,
                                  const std::vector<Variant>& variants,
                                  const std::vector<Factor>& factors, SignalToNoise kind);

}  // namespace grainlab::campaign
