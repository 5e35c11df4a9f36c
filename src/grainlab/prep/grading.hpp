#pragma once
// Particle size distributions (gradings) as geotechnical practice states them: percent
// passing BY MASS as a function of sieve size (docs/theory/sample-preparation.md). A grading
// is given in one of four ways, and diameters are drawn so that a sample's mass grading
// follows the curve: the number distribution is the mass distribution weighted by d^-3.
//
//   GradingSpec spec{UniformityGrading{0.3e-3, 3.0}};  // d50 = 0.3 mm, Cu = 3
//   RandomStream random(seed);
//   std::vector<double> diameters = draw_diameters(spec, 20000, random);
//   CharacteristicDiameters wanted = requested_diameters(spec);
//   GradingStatistics got = grading_statistics(diameters);
//
// All sizes are diameters in metres; percentages are in [0, 100].
#include <cstddef>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "grainlab/prep/grading_statistics.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

// (a) Every particle has this diameter.
struct MonodisperseGrading {
    double diameter = 0.0;
};

// (b) Diameters uniform BY NUMBER in [diameter_min, diameter_max] (as the random gas draws
// radii). By mass this is not uniform: percent passing = 100 (d^4 - dmin^4) / (dmax^4 - dmin^4).
struct UniformNumberGrading {
    double diameter_min = 0.0, diameter_max = 0.0;
};

// (c) A log-linear curve by mass through d50 with Cu = d60/d10: percent passing
// P(d) = 50 + 50 ln(d/d50) / ln(Cu), from 0 at d_min = d50/Cu to 100 at d_max = d50 Cu,
// so d10 = d50 Cu^-0.8, d30 = d50 Cu^-0.4, d60 = d50 Cu^0.2, Cc = Cu^-0.2 and
// d_max/d_min = Cu^2. Cu = 1 is monodisperse.
struct UniformityGrading {
    double d50 = 0.0;
    double coefficient_of_uniformity = 1.0;
};

// One point of a sieve analysis: the percentage of the mass finer than `size`.
struct SievePoint {
    double size = 0.0;             // sieve opening, m
    double percent_passing = 0.0;  // by mass, 0..100
};

// (d) A tabulated grading curve: sizes strictly increasing, percent passing non-decreasing,
// 100 at the last sieve. Between sieves the curve is linear in log d. The mass passing the
// first (finest) sieve has no size below it and is given the first sieve's size.
struct TabulatedGrading {
    std::vector<SievePoint> sieves;
};

using GradingCurve =
    std::variant<MonodisperseGrading, UniformNumberGrading, UniformityGrading, TabulatedGrading>;

struct GradingSpec {
    GradingSpec() = default;
    explicit GradingSpec(GradingCurve curve_, std::optional<double> max_size_ratio_ = {})
        : curve(std::move(curve_)), max_size_ratio(max_size_ratio_) {}

    GradingCurve curve;
    // Optional cap on d_max/d_min for the curve kinds (c) and (d): the mass finer than
    // d_max / max_size_ratio is given that size, so the curve above the cut is unchanged and
    // far fewer (and no tiny) particles carry the fines. With kind (b) a ratio above the cap is
    // refused; kind (a) always satisfies it.
    std::optional<double> max_size_ratio;
};

// Throws InputError (naming the grading kind, what was expected and what was found) when the
// specification is not a valid grading. The functions below validate too.
void validate(const GradingSpec& spec);

// The requested curve (after the cap): percent passing by mass at a size, and the size at
// which a given percentage passes (log-linear between the curve's points).
double percent_passing(const GradingSpec& spec, double diameter);
double diameter_at_passing(const GradingSpec& spec, double percent);

// d10, d30, d50, d60, Cu, Cc and the size range of the requested curve.
CharacteristicDiameters requested_diameters(const GradingSpec& spec);

// `count` diameters whose mass grading follows the curve, in random order. The number
// distribution's quantile function is sampled once per equal-probability stratum
// ((i + u_i)/count for i = 0..count-1), which follows the curve far more closely than
// independent draws, then the diameters are shuffled. Only exact IEEE operations are used
// (portable_math.hpp), so the same stream gives the same diameters on every platform.
std::vector<double> draw_diameters(const GradingSpec& spec, std::size_t count,
                                   RandomStream& random);

}  // namespace grainlab::prep
