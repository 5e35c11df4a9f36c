// Rose diagrams in the x-y, x-z, y-z planes (paper 002, Figs 8, 10, 11), their coefficient of
// variation (Fig 9), and the representative-volume spread, on contacts at known angles.
#include "grainlab/analysis/rose_diagram.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "grainlab/analysis/representative_volume.hpp"
#include "grainlab/analysis/sample_statistics.hpp"

namespace grainlab::analysis {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Columns of a contact set built one contact at a time.
struct Contacts {
    std::vector<Vec3> direction;
    std::vector<double> fn, ft, dissipation;
    std::vector<std::uint8_t> sliding;

    void add(Vec3 d, double normal, double tangential, bool slides, double dissipated) {
        direction.push_back(d);
        fn.push_back(normal);
        ft.push_back(tangential);
        sliding.push_back(slides ? 1 : 0);
        dissipation.push_back(dissipated);
    }
    ContactSet set() const { return {direction, fn, ft, sliding, dissipation}; }
};

TEST(RoseDiagram, AnglesFoldIntoZeroTo180FromThePlanesFirstAxis) {
    EXPECT_NEAR(rose_angle_degrees({1, 0, 0}, RosePlane::xz), 0.0, 1e-12);
    EXPECT_NEAR(rose_angle_degrees({0, 0, 1}, RosePlane::xz), 90.0, 1e-12);
    EXPECT_NEAR(rose_angle_degrees({-1, 0, 0}, RosePlane::xz), 0.0, 1e-12);  // 180 folds to 0
    EXPECT_NEAR(rose_angle_degrees({-1, 0, -1}, RosePlane::xz), 45.0, 1e-12);
    EXPECT_NEAR(rose_angle_degrees({1, 0, -1}, RosePlane::xz), 135.0, 1e-12);
    EXPECT_NEAR(rose_angle_degrees({5, 1, 1}, RosePlane::yz), 45.0, 1e-12);  // x is ignored
    EXPECT_LT(rose_angle_degrees({0, 0, 3}, RosePlane::xy), 0.0);            // no projection on x-y
}

TEST(RoseDiagram, ContactsAtKnownAnglesLandInTheirBins) {
    Contacts c;
    // x-z plane contacts at 5, 35 (given as the opposite direction, 215), 90 (exactly along z,
    // so that its x-y projection vanishes) and 175 degrees.
    for (double a : {5.0, 215.0, 175.0})
        c.add({std::cos(a * deg), 0.0, std::sin(a * deg)}, 1.0, 0.1, false, 0.0);
    c.add({0.0, 0.0, 1.0}, 1.0, 0.1, false, 0.0);
    const RoseDiagram xz = rose_diagram(c.set(), RosePlane::xz);
    EXPECT_EQ(xz.contacts, 4u);
    for (std::size_t k = 0; k < RoseDiagram::bin_count; ++k) {
        const bool occupied = k == 0 || k == 3 || k == 9 || k == 17;
        EXPECT_EQ(xz.bins[k].contacts, occupied ? 1u : 0u) << "bin " << k;
    }
    // In x-y the contacts lie along x (bin 0), the one at 90 degrees has no projection.
    const RoseDiagram xy = rose_diagram(c.set(), RosePlane::xy);
    EXPECT_EQ(xy.contacts, 3u);
    EXPECT_EQ(xy.bins[0].contacts, 3u);
    // In y-z every projection is along z: bin 9.
    const RoseDiagram yz = rose_diagram(c.set(), RosePlane::yz);
    EXPECT_EQ(yz.bins[9].contacts, 4u);
}

TEST(RoseDiagram, BinMeansSlidingAndDissipation) {
    Contacts c;
    // Two contacts at 44 and 46 degrees in x-z (bins 4 and 4: [40, 50)), one at 125.
    c.add({std::cos(44 * deg), 0, std::sin(44 * deg)}, 1.0, 0.5, true, 2e-3);
    c.add({std::cos(46 * deg), 0, std::sin(46 * deg)}, 3.0, 0.3, false, 1e-3);
    c.add({std::cos(125 * deg), 0, std::sin(125 * deg)}, 2.0, 0.5, true, 4e-3);
    const RoseDiagram xz = rose_diagram(c.set(), RosePlane::xz);
    const RoseBin& b = xz.bins[4];
    EXPECT_EQ(b.contacts, 2u);
    EXPECT_EQ(b.sliding, 1u);
    EXPECT_NEAR(b.mean_normal_force, 2.0, 1e-15);
    EXPECT_NEAR(b.mean_tangential_force, 0.4, 1e-15);
    EXPECT_NEAR(b.mean_force_ratio, 0.3, 1e-15);  // (0.5 / 1 + 0.3 / 3) / 2
    EXPECT_NEAR(b.sliding_fraction, 0.5, 1e-15);
    EXPECT_NEAR(b.friction_dissipation, 3e-3, 1e-18);
    EXPECT_EQ(xz.bins[12].contacts, 1u);
    EXPECT_NEAR(xz.bins[12].friction_dissipation, 4e-3, 1e-18);
    EXPECT_NEAR(xz.bins[12].sliding_fraction, 1.0, 1e-15);
}

TEST(RoseDiagram, BinsDoNotDependOnStorageOrder) {
    Contacts forward, reverse;
    for (int j = 0; j < 40; ++j) {
        const double a = 7.3 * j * deg, b = 3.1 * j * deg;
        forward.add({std::cos(a) * std::cos(b), std::sin(b), std::sin(a)}, 1.0 + 0.1 * j, 0.02 * j,
                    j % 3 == 0, 1e-4 * j);
    }
    for (int j = 39; j >= 0; --j)
        reverse.add(forward.direction[j], forward.fn[j], forward.ft[j], forward.sliding[j] != 0,
                    forward.dissipation[j]);
    const auto a = rose_diagrams(forward.set()), b = rose_diagrams(reverse.set());
    for (int plane = 0; plane < 3; ++plane)
        for (std::size_t k = 0; k < RoseDiagram::bin_count; ++k) {
            const RoseBin &x = a[plane].bins[k], &y = b[plane].bins[k];
            EXPECT_EQ(x.contacts, y.contacts);
            EXPECT_EQ(x.sliding, y.sliding);
            EXPECT_NEAR(x.mean_normal_force, y.mean_normal_force, 1e-14);
            EXPECT_NEAR(x.mean_force_ratio, y.mean_force_ratio, 1e-14);
            EXPECT_NEAR(x.friction_dissipation, y.friction_dissipation, 1e-17);
        }
}

TEST(RoseDiagram, UniformBinsHaveZeroCoefficientOfVariation) {
    // Directions (cos a, cos a, sin a) sit at angle a in both x-z and y-z: one contact per bin
    // in each plane, each with the same dissipation.
    Contacts c;
    for (int k = 0; k < 18; ++k) {
        const double a = (5.0 + 10.0 * k) * deg;
        c.add({std::cos(a), std::cos(a), std::sin(a)}, 1.0, 0.2, true, 1e-3);
    }
    const auto roses = rose_diagrams(c.set());
    for (const RoseDiagram* rose : {&roses[1], &roses[2]})
        for (const RoseBin& bin : rose->bins) EXPECT_EQ(bin.contacts, 1u);
    EXPECT_NEAR(dissipation_anisotropy(std::span<const RoseDiagram>(roses).subspan(1, 2)), 0.0,
                1e-12);
    const std::array<RoseDiagram, 2> planes{roses[1], roses[2]};
    EXPECT_EQ(bin_values(planes, &RoseBin::friction_dissipation).size(), 36u);
}

TEST(RoseDiagram, CoefficientOfVariationOfKnownValues) {
    // Mean 2, population standard deviation 1.
    EXPECT_NEAR(coefficient_of_variation(std::vector<double>{1, 1, 3, 3}), 0.5, 1e-15);
    EXPECT_NEAR(coefficient_of_variation(std::vector<double>{0, 0, 0}), 0.0, 1e-15);
    // Each contact projects on both planes: (1, 0, 1) at 45 degrees in x-z and 90 in y-z,
    // (0, 1, 1) the other way round. 4 of the 36 bins carry 1, the rest 0: mean 1/9,
    // standard deviation sqrt(8)/9, c_v = sqrt(8).
    Contacts c;
    c.add({1, 0, 1}, 1, 0.25, true, 1.0);
    c.add({0, 1, 1}, 1, 0.25, true, 1.0);
    const auto roses = rose_diagrams(c.set());
    EXPECT_NEAR(dissipation_anisotropy(std::span<const RoseDiagram>(roses).subspan(1, 2)),
                std::sqrt(8.0), 1e-12);
}

TEST(RepresentativeVolume, SpreadOfLayerStressAndVoidRatio) {
    // Eight layers: stress 100 kPa except one at 110 and one at 90; void ratio uniform.
    const std::vector<double> stress{1e5, 1e5, 1e5, 1.1e5, 0.9e5, 1e5, 1e5, 1e5};
    const std::vector<double> e(8, 0.55);
    const RepresentativeVolume rve = representative_volume(stress, e);
    EXPECT_NEAR(rve.stress.max_relative_deviation, 0.1, 1e-12);
    EXPECT_NEAR(rve.stress.coefficient_of_variation, 0.05, 1e-12);  // sqrt(2 (1e4)^2 / 8) / 1e5
    EXPECT_NEAR(rve.void_ratio.coefficient_of_variation, 0.0, 1e-15);
    EXPECT_TRUE(rve.within(0.1 + 1e-9));
    EXPECT_FALSE(rve.within(0.05));
    EXPECT_THROW(representative_volume(stress, std::vector<double>(7, 0.55)),
                 std::invalid_argument);
}

// In the plane (2D) the measure is of the x-y diagram's 18 bins: one contact in each, alike,
// gives 0; all in one bin gives the c_v of one full bin among 18, sqrt(17).
TEST(RoseDiagram, ThePlanesMeasureIsOfItsOwnDiagram) {
    Contacts c;
    for (int k = 0; k < 18; ++k) {
        const double a = (5.0 + 10.0 * k) * deg;
        c.add({std::cos(a), std::sin(a), 0.0}, 1.0, 0.2, true, 1e-3);
    }
    const auto roses = rose_diagrams(c.set());
    EXPECT_NEAR(contact_anisotropy(std::span<const RoseDiagram>(roses).first(1)), 0.0, 1e-12);
    Contacts along_x;
    for (int k = 0; k < 5; ++k) along_x.add({1.0, 0.0, 0.0}, 1.0, 0.2, true, 1e-3);
    const auto aligned = rose_diagrams(along_x.set());
    EXPECT_NEAR(contact_anisotropy(std::span<const RoseDiagram>(aligned).first(1)),
                std::sqrt(17.0), 1e-12);
}

}  // namespace
}  // namespace grainlab::analysis
