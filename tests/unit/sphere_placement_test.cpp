// Random placement of graded spheres: no overlaps (brute force, periodic images included),
// every sphere inside its region, the solid fraction it reports, the reduced-size placement,
// reproducibility, and clear failures.
#include "grainlab/prep/sphere_placement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/grading.hpp"
#include "grainlab/prep/overlap_check.hpp"

namespace grainlab::prep {
namespace {

constexpr double mm = 1e-3;

std::vector<double> graded_radii(const GradingSpec& spec, std::size_t count, RandomStream& r) {
    return radii_of(draw_diameters(spec, count, r));
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Smallest gap between any two placed spheres, by the nearest image along periodic axes.
double smallest_gap(const Placement& p, const boundary::PeriodicBox* box = nullptr) {
    double gap = INFINITY;
    const auto& s = p.spheres;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j) {
            Vec3 d = s[j].position - s[i].position;
            for (int a = 0; a < 3; ++a)
                if (box && box->periodic[a])
                    d[a] -= box->length[a] * std::round(d[a] / box->length[a]);
            gap = std::min(gap, norm(d) - s[i].radius - s[j].radius);
        }
    return gap;
}

// Every request radius placed once, at radius_factor times its size, largest first.
void expect_all_placed(const PlacementRequest& q, const Placement& p) {
    ASSERT_EQ(p.spheres.size(), q.radii.size());
    std::vector<bool> seen(q.radii.size(), false);
    double volume = 0.0;
    for (std::size_t k = 0; k < p.spheres.size(); ++k) {
        const PlacedSphere& s = p.spheres[k];
        ASSERT_LT(s.source, q.radii.size());
        EXPECT_FALSE(seen[s.source]);
        seen[s.source] = true;
        EXPECT_EQ(s.radius, q.radius_factor * q.radii[s.source]);
        if (k > 0) {
            EXPECT_LE(s.radius, p.spheres[k - 1].radius);
        }
        volume += sphere_volume(s.radius);
    }
    EXPECT_NEAR(p.solid_fraction, volume / region_volume(q.region), 1e-12);
}

TEST(SpherePlacement, CylinderHoldsAGradedSampleWithoutOverlaps) {
    RandomStream random(21);
    const CylinderRegion cylinder{{0.01, -0.02, 0}, 5.5 * mm, 0.0, 18 * mm};
    PlacementRequest q{graded_radii(GradingSpec{UniformityGrading{0.8 * mm, 2.0}}, 3000, random),
                       cylinder};
    const Placement p = place_spheres(q, random);
    expect_all_placed(q, p);
    EXPECT_GE(smallest_gap(p), 0.0);
    EXPECT_NEAR(p.region_volume, std::numbers::pi * 5.5 * 5.5 * 18 * mm * mm * mm, 1e-15);
    EXPECT_GT(p.solid_fraction, 0.2);  // 0.25 requested
    std::size_t near_wall = 0;
    for (const auto& s : p.spheres) {
        const double rho = std::hypot(s.position.x - 0.01, s.position.y + 0.02);
        EXPECT_LE(rho + s.radius, cylinder.radius * (1 + 1e-12));
        EXPECT_GE(s.position.z - s.radius, cylinder.z_min);
        EXPECT_LE(s.position.z + s.radius, cylinder.z_max);
        near_wall += rho + s.radius > cylinder.radius - 0.1 * mm;
    }
    EXPECT_GT(near_wall, 20u);  // the inner surface bounds the sample, not a smaller circle
}

TEST(SpherePlacement, PeriodicCellHasNoOverlapThroughImages) {
    RandomStream random(8);
    const boundary::PeriodicBox box{{-5 * mm, 0, 2 * mm}, {12 * mm, 10 * mm, 11 * mm}};
    PlacementRequest q{graded_radii(GradingSpec{UniformityGrading{0.7 * mm, 2.0}}, 2000, random),
                       PeriodicRegion{box}};
    const Placement p = place_spheres(q, random);
    expect_all_placed(q, p);
    EXPECT_GE(smallest_gap(p, &box), 0.0);
    std::size_t straddling = 0;
    for (const auto& s : p.spheres)
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(s.position[a], box.origin[a]);
            EXPECT_LT(s.position[a], box.origin[a] + box.length[a]);
            straddling += s.position[a] - s.radius < box.origin[a] ||
                          s.position[a] + s.radius > box.origin[a] + box.length[a];
        }
    EXPECT_GT(straddling, 50u);  // the images were really used
}

TEST(SpherePlacement, BoxAtHalfSizeForLaterGrowth) {
    RandomStream random(4);
    const BoxRegion box{{0, 0, 0}, {14 * mm, 14 * mm, 14 * mm}};
    PlacementRequest q{
        graded_radii(
            GradingSpec{TabulatedGrading{{{0.8 * mm, 0}, {1.6 * mm, 30}, {2.4 * mm, 100}}}}, 1500,
            random),
        box};
    q.radius_factor = 0.5;
    const Placement p = place_spheres(q, random);
    expect_all_placed(q, p);
    EXPECT_GE(smallest_gap(p), 0.0);
    for (const auto& s : p.spheres)
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(s.position[a] - s.radius, box.min[a]);
            EXPECT_LE(s.position[a] + s.radius, box.max[a]);
        }
    EXPECT_NEAR(p.solid_fraction_at_full_size, 8.0 * p.solid_fraction, 1e-12);
    EXPECT_GT(p.solid_fraction_at_full_size, 0.6);  // beyond what full-size placement reaches
}

TEST(SpherePlacement, WideGradingIsPlacedOnAFineGrid) {
    // Size ratio 20 (Cu = 5 capped at 20): the grid is sized to the median sphere, the large
    // ones listed in many cells. Checked by the independent overlap finder.
    RandomStream random(2);
    const GradingSpec spec{UniformityGrading{1 * mm, 5.0}, 20.0};
    PlacementRequest q{graded_radii(spec, 8000, random), {}};
    double solid = 0.0;
    for (double r : q.radii) solid += sphere_volume(r);
    const double side = std::cbrt(solid / 0.3);  // a solid fraction of 0.3
    const boundary::PeriodicBox box{{0, 0, 0}, {side, side, side}};
    q.region = PeriodicRegion{box};
    const Placement p = place_spheres(q, random);
    expect_all_placed(q, p);
    EXPECT_NEAR(p.solid_fraction, 0.3, 1e-9);
    std::vector<Vec3> x;
    std::vector<double> r;
    for (const auto& s : p.spheres) {
        x.push_back(s.position);
        r.push_back(s.radius);
    }
    EXPECT_GT(*std::max_element(r.begin(), r.end()) / *std::min_element(r.begin(), r.end()), 15.0);
    EXPECT_FALSE(find_overlap(x, r, box, 0.0).has_value());
}

TEST(SpherePlacement, SameStreamSamePlacement) {
    const auto place = [](std::uint64_t seed) {
        RandomStream random(seed);
        PlacementRequest q{graded_radii(GradingSpec{UniformityGrading{1 * mm, 1.5}}, 500, random),
                           BoxRegion{{0, 0, 0}, {15 * mm, 15 * mm, 15 * mm}}};
        return place_spheres(q, random);
    };
    const Placement a = place(9), b = place(9), c = place(10);
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
    for (std::size_t i = 0; i < a.spheres.size(); ++i) {
        EXPECT_EQ(a.spheres[i].position, b.spheres[i].position);
        EXPECT_EQ(a.spheres[i].radius, b.spheres[i].radius);
        EXPECT_EQ(a.spheres[i].source, b.spheres[i].source);
    }
    EXPECT_NE(a.spheres[0].position, c.spheres[0].position);
}

TEST(SpherePlacement, SaysHowManyFitAndTheSolidFractionReached) {
    RandomStream random(1);
    PlacementRequest q{std::vector<double>(3000, 1 * mm),
                       CylinderRegion{{0, 0, 0}, 10 * mm, 0, 20 * mm}};
    q.attempts_per_sphere = 1000;
    try {
        place_spheres(q, random);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("of 3000 spheres fit"), std::string::npos) << m;
        EXPECT_NE(m.find("solid fraction of 0."), std::string::npos) << m;
    }
}

TEST(SpherePlacement, RefusesInvalidRequests) {
    RandomStream random(1);
    const auto refusal = [&](PlacementRequest q) -> std::string {
        try {
            place_spheres(q, random);
        } catch (const InputError& e) {
            return e.what();
        }
        return "accepted";
    };
    const std::vector<double> radii{1 * mm, 0.5 * mm};
    const auto says = [](const std::string& m, const std::string& words) {
        EXPECT_NE(m.find(words), std::string::npos) << m;
    };
    says(refusal({radii, CylinderRegion{{0, 0, 0}, 0.8 * mm, 0, 10 * mm}}),
         "narrower than the largest diameter");
    says(refusal({radii, CylinderRegion{{0, 0, 0}, 0.0, 0, 10 * mm}}), "radius must be a positive");
    says(refusal({radii, BoxRegion{{0, 0, 0}, {1, -1, 1}}}), "expected y_min < y_max");
    says(refusal({radii, PeriodicRegion{{{0, 0, 0}, {1, 1, 0}}}}),
         "length along z must be positive");
    says(refusal({{1 * mm, -1 * mm}, BoxRegion{{0, 0, 0}, {1, 1, 1}}}), "radius 2 must be");
    PlacementRequest shrunk{radii, BoxRegion{{0, 0, 0}, {1, 1, 1}}};
    shrunk.radius_factor = 0.0;
    says(refusal(shrunk), "radius factor must be positive");
    EXPECT_TRUE(place_spheres({{}, BoxRegion{{0, 0, 0}, {1, 1, 1}}}, random).spheres.empty());
}

}  // namespace
}  // namespace grainlab::prep
