#include "grainlab/prep/grading.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/portable_math.hpp"

namespace grainlab::prep {
namespace {

// Every grading reduces to one of two shapes.
// A curve linear in log d between its points, the first point's percentage lumped at its size
// (kinds a, c, d). Sizes strictly increase, only the last point passes 100 percent, and at most
// the first passes 0.
struct LogLinearCurve {
    std::vector<PassingPoint> points;
};
// Diameters uniform by number (kind b).
struct UniformNumberRange {
    double d_min = 0.0, d_max = 0.0;
};
using CurveShape = std::variant<LogLinearCurve, UniformNumberRange>;

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;  // clang 14 does not deduce aggregates' arguments

void require_positive_length(double value, const char* grading, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw InputError(fmt::format("{} grading: {} must be a positive length in m, found {}",
                                     grading, name, value));
}

// Percent passing on a log-linear curve at a size inside it; portable_log keeps the result
// (which sets the weights the diameters are drawn with) the same on every platform.
double log_linear_passing(const LogLinearCurve& curve, double d) {
    const auto& p = curve.points;
    if (d < p.front().diameter) return 0.0;
    if (d >= p.back().diameter) return 100.0;
    const auto above = std::upper_bound(
        p.begin(), p.end(), d, [](double x, const PassingPoint& q) { return x < q.diameter; });
    const PassingPoint& below = *(above - 1);
    return below.percent_passing + (above->percent_passing - below.percent_passing) *
                                       portable_log(d / below.diameter) /
                                       portable_log(above->diameter / below.diameter);
}

LogLinearCurve tabulated_curve(const TabulatedGrading& table) {
    const auto& s = table.sieves;
    if (s.empty()) throw InputError("grading curve: expected at least one sieve, found none");
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (!(s[k].size > 0.0) || !std::isfinite(s[k].size))
            throw InputError(
                fmt::format("grading curve: sieve {} size must be a positive length in m, found {}",
                            k + 1, s[k].size));
        if (!(s[k].percent_passing >= 0.0 && s[k].percent_passing <= 100.0))
            throw InputError(fmt::format(
                "grading curve: sieve {} ({} m) percent passing must lie in [0, 100], found {}",
                k + 1, s[k].size, s[k].percent_passing));
        if (k == 0) continue;
        if (!(s[k].size > s[k - 1].size))
            throw InputError(fmt::format(
                "grading curve: sieve sizes must increase, but sieve {} ({} m) follows sieve {} "
                "({} m)",
                k + 1, s[k].size, k, s[k - 1].size));
        if (s[k].percent_passing < s[k - 1].percent_passing)
            throw InputError(fmt::format(
                "grading curve: percent passing must not decrease with size, but sieve {} ({} m) "
                "passes {} after {} at sieve {} ({} m)",
                k + 1, s[k].size, s[k].percent_passing, s[k - 1].percent_passing, k,
                s[k - 1].size));
    }
    if (s.back().percent_passing != 100.0)
        throw InputError(fmt::format(
            "grading curve: the last (largest) sieve must pass 100 percent, found {} at {} m",
            s.back().percent_passing, s.back().size));
    // Sieves that add no mass are dropped: leading ones that pass nothing (but the last of
    // them, where the curve starts) and trailing ones after the curve reaches 100.
    std::size_t first = 0;
    while (first + 1 < s.size() && s[first + 1].percent_passing == 0.0) ++first;
    LogLinearCurve curve;
    for (std::size_t k = first; k < s.size(); ++k) {
        curve.points.push_back({s[k].size, s[k].percent_passing});
        if (s[k].percent_passing == 100.0) break;
    }
    return curve;
}

LogLinearCurve uniformity_curve(const UniformityGrading& g) {
    require_positive_length(g.d50, "Cu", "d50");
    if (!(g.coefficient_of_uniformity >= 1.0) || !std::isfinite(g.coefficient_of_uniformity))
        throw InputError(fmt::format(
            "Cu grading: the coefficient of uniformity d60/d10 must be at least 1, found {}",
            g.coefficient_of_uniformity));
    const double cu = g.coefficient_of_uniformity;
    if (cu == 1.0) return {{{g.d50, 100.0}}};
    // P = 50 + 50 ln(d/d50)/ln(Cu) is 0 at d50/Cu and 100 at d50 Cu.
    return {{{g.d50 / cu, 0.0}, {g.d50 * cu, 100.0}}};
}

// The mass finer than d_max/ratio is given that size (GradingSpec::max_size_ratio).
LogLinearCurve capped(LogLinearCurve curve, double ratio) {
    const double cut = curve.points.back().diameter / ratio;
    if (!(cut > curve.points.front().diameter)) return curve;
    LogLinearCurve result;
    result.points.push_back({cut, log_linear_passing(curve, cut)});
    for (const PassingPoint& p : curve.points)
        if (p.diameter > cut) result.points.push_back(p);
    return result;
}

CurveShape shape_of(const GradingSpec& spec) {
    const auto& ratio = spec.max_size_ratio;
    if (ratio && !(*ratio >= 1.0 && std::isfinite(*ratio)))
        throw InputError(fmt::format(
            "grading: max_size_ratio (d_max/d_min) must be at least 1, found {}", *ratio));
    const auto capped_if_asked = [&](LogLinearCurve c) -> CurveShape {
        return ratio ? capped(std::move(c), *ratio) : c;
    };
    return std::visit(
        Overloaded{
            [&](const MonodisperseGrading& g) -> CurveShape {
                require_positive_length(g.diameter, "monodisperse", "diameter");
                return LogLinearCurve{{{g.diameter, 100.0}}};
            },
            [&](const UniformNumberGrading& g) -> CurveShape {
                require_positive_length(g.diameter_min, "uniform", "diameter_min");
                require_positive_length(g.diameter_max, "uniform", "diameter_max");
                if (g.diameter_max < g.diameter_min)
                    throw InputError(fmt::format(
                        "uniform grading: expected diameter_min <= diameter_max, found {} and {} m",
                        g.diameter_min, g.diameter_max));
                if (ratio && g.diameter_max > *ratio * g.diameter_min)
                    throw InputError(fmt::format(
                        "uniform grading: d_max/d_min = {} exceeds max_size_ratio {}: raise "
                        "diameter_min",
                        g.diameter_max / g.diameter_min, *ratio));
                return UniformNumberRange{g.diameter_min, g.diameter_max};
            },
            [&](const UniformityGrading& g) { return capped_if_asked(uniformity_curve(g)); },
            [&](const TabulatedGrading& g) { return capped_if_asked(tabulated_curve(g)); },
        },
        spec.curve);
}

// Uniform by number in [a, b]: the mass finer than d grows as d^4 - a^4.
double uniform_number_passing(const UniformNumberRange& u, double d) {
    if (d >= u.d_max) return 100.0;
    if (d < u.d_min) return 0.0;
    const double a4 = std::pow(u.d_min, 4), b4 = std::pow(u.d_max, 4);
    return 100.0 * (std::pow(d, 4) - a4) / (b4 - a4);
}

double uniform_number_diameter(const UniformNumberRange& u, double percent) {
    const double a4 = std::pow(u.d_min, 4), b4 = std::pow(u.d_max, 4);
    const double f = std::clamp(percent / 100.0, 0.0, 1.0);
    return std::sqrt(std::sqrt(a4 + f * (b4 - a4)));
}

// Inverse transform sampling of the number distribution of a log-linear curve. A segment
// [a, b] carrying the mass fraction w is uniform by mass in ln d, so its number density in
// ln d is proportional to w / ln(b/a) d^-3: it holds N_k ~ w / ln(b/a) (a^-3 - b^-3) / 3
// particles, and within it the number finer than d is (a^-3 - d^-3) / (a^-3 - b^-3), inverted
// as d = a (1 - f (1 - (a/b)^3))^(-1/3). The first point's lump holds P_0 / d_0^3.
class LogLinearSampler {
  public:
    explicit LogLinearSampler(const LogLinearCurve& curve) : points_(curve.points) {
        // Weights in units of d_0^-3 (sizes as ratios to the smallest) so they stay near 1.
        const double d0 = points_.front().diameter;
        double total = points_.front().percent_passing;
        cumulative_.push_back(total);
        for (std::size_t k = 1; k < points_.size(); ++k) {
            const double a = points_[k - 1].diameter / d0, b = points_[k].diameter / d0;
            const double w = points_[k].percent_passing - points_[k - 1].percent_passing;
            const double r = (a / b) * (a / b) * (a / b);
            total += w / portable_log(b / a) * (1.0 - r) / (3.0 * a * a * a);
            cumulative_.push_back(total);
        }
        for (double& c : cumulative_) c /= total;
    }

    // The diameter at number fraction u in [0, 1].
    double diameter(double u) const {
        const auto k = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
            std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin(),
            static_cast<std::ptrdiff_t>(cumulative_.size()) - 1));
        if (k == 0) return points_.front().diameter;
        const double a = points_[k - 1].diameter, b = points_[k].diameter;
        const double f =
            std::clamp((u - cumulative_[k - 1]) / (cumulative_[k] - cumulative_[k - 1]), 0.0, 1.0);
        const double r = (a / b) * (a / b) * (a / b);
        return std::min(b, a * portable_cbrt(1.0 / (1.0 - f * (1.0 - r))));
    }

  private:
    std::vector<PassingPoint> points_;
    std::vector<double> cumulative_;  // number fraction up to and including each piece
};

}  // namespace

void validate(const GradingSpec& spec) { shape_of(spec); }

double percent_passing(const GradingSpec& spec, double diameter) {
    return std::visit(
        Overloaded{
            [&](const LogLinearCurve& c) { return log_linear_passing(c, diameter); },
            [&](const UniformNumberRange& u) { return uniform_number_passing(u, diameter); },
        },
        shape_of(spec));
}

double diameter_at_passing(const GradingSpec& spec, double percent) {
    return std::visit(
        Overloaded{
            [&](const LogLinearCurve& c) { return diameter_at_passing(c.points, percent); },
            [&](const UniformNumberRange& u) { return uniform_number_diameter(u, percent); },
        },
        shape_of(spec));
}

CharacteristicDiameters requested_diameters(const GradingSpec& spec) {
    return std::visit(
        Overloaded{
            [](const LogLinearCurve& c) {
                return characteristic_diameters(
                    [&](double percent) { return diameter_at_passing(c.points, percent); },
                    c.points.front().diameter, c.points.back().diameter);
            },
            [](const UniformNumberRange& u) {
                return characteristic_diameters(
                    [&](double percent) { return uniform_number_diameter(u, percent); }, u.d_min,
                    u.d_max);
            },
        },
        shape_of(spec));
}

std::vector<double> draw_diameters(const GradingSpec& spec, std::size_t count,
                                   RandomStream& random) {
    const CurveShape shape = shape_of(spec);
    std::vector<double> diameters(count);
    const auto stratum = [&](std::size_t i) {
        return (static_cast<double>(i) + random.uniform()) / static_cast<double>(count);
    };
    if (const auto* u = std::get_if<UniformNumberRange>(&shape)) {
        for (std::size_t i = 0; i < count; ++i)
            diameters[i] = std::min(u->d_max, u->d_min + (u->d_max - u->d_min) * stratum(i));
    } else {
        const LogLinearSampler sampler(std::get<LogLinearCurve>(shape));
        for (std::size_t i = 0; i < count; ++i) diameters[i] = sampler.diameter(stratum(i));
    }
    // Fisher-Yates, so that the order carries no size trend.
    for (std::size_t i = count; i > 1; --i) {
        const auto j = std::min(i - 1, static_cast<std::size_t>(random.uniform() * i));
        std::swap(diameters[i - 1], diameters[j]);
    }
    return diameters;
}

}  // namespace grainlab::prep
