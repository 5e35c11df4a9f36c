// The random gas of [sample.gas]: no overlaps (checked by brute force, periodic images
// included), inside its region, the requested speed, reproducible bit for bit, and a clear
// failure when it cannot fit. Also the overlap check used for imported CSV packings.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/overlap_check.hpp"
#include "grainlab/prep/random_gas.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {
namespace {

GasRequest periodic_request() {
    GasRequest q;
    q.count = 400;
    q.radius_min = 0.5e-3;
    q.radius_max = 1.0e-3;
    q.region_min = {0, 0, 0};
    q.region_max = {0.02, 0.02, 0.02};
    q.speed = 0.1;
    q.seed = 7;
    q.box = boundary::PeriodicBox{{0, 0, 0}, {0.02, 0.02, 0.02}, {true, true, true}};
    return q;
}

// Smallest gap between any two spheres, by the nearest image where the box is periodic.
double smallest_gap(const std::vector<GasParticle>& gas, const GasRequest& q) {
    double gap = INFINITY;
    for (std::size_t i = 0; i < gas.size(); ++i)
        for (std::size_t j = i + 1; j < gas.size(); ++j) {
            Vec3 d = gas[j].position - gas[i].position;
            for (int a = 0; a < 3; ++a)
                if (q.box && q.box->periodic[a])
                    d[a] -= q.box->length[a] * std::round(d[a] / q.box->length[a]);
            gap = std::min(gap, norm(d) - gas[i].radius - gas[j].radius);
        }
    return gap;
}

TEST(RandomGas, PeriodicGasHasNoOverlapThroughImages) {
    const GasRequest q = periodic_request();
    const auto gas = place_random_gas(q);
    ASSERT_EQ(gas.size(), q.count);
    EXPECT_GE(smallest_gap(gas, q), 0.0);
    for (const auto& p : gas) {
        EXPECT_GE(p.radius, q.radius_min);
        EXPECT_LE(p.radius, q.radius_max);
        EXPECT_NEAR(norm(p.velocity), q.speed, 1e-15);
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(p.position[a], 0.0);
            EXPECT_LT(p.position[a], 0.02);
        }
    }
    // With 400 spheres, some must straddle a periodic face: the images were really used.
    std::size_t straddling = 0;
    for (const auto& p : gas)
        for (int a = 0; a < 3; ++a)
            straddling += p.position[a] < p.radius || p.position[a] > 0.02 - p.radius;
    EXPECT_GT(straddling, 10u);
}

TEST(RandomGas, BoundedRegionKeepsSpheresInsideAndClearOfWalls) {
    GasRequest q = periodic_request();
    q.box.reset();
    q.region_max = {0.02, 0.02, 0.04};
    boundary::PlaneWall slope;
    slope.name = "slope";
    slope.point = {0, 0, 0.01};
    slope.normal = Vec3{0, 1, 1} * (1 / std::sqrt(2.0));
    q.walls.push_back(slope);
    const auto gas = place_random_gas(q);
    ASSERT_EQ(gas.size(), q.count);
    EXPECT_GE(smallest_gap(gas, q), 0.0);
    for (const auto& p : gas) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(p.position[a] - p.radius, q.region_min[a]);
            EXPECT_LE(p.position[a] + p.radius, q.region_max[a]);
        }
        EXPECT_GE(q.walls[0].distance(p.position), p.radius);
    }
}

TEST(RandomGas, SameSeedSameBitsOtherSeedOtherGas) {
    const GasRequest q = periodic_request();
    const auto a = place_random_gas(q), b = place_random_gas(q);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].position, b[i].position);
        EXPECT_EQ(a[i].velocity, b[i].velocity);
        EXPECT_EQ(a[i].radius, b[i].radius);
    }
    GasRequest other = q;
    other.seed = 8;
    EXPECT_NE(place_random_gas(other)[0].position, a[0].position);
}

TEST(RandomGas, StreamIsPinnedAcrossPlatforms) {
    // std::mt19937_64 is specified to the bit (its 10000th output for the default seed is
    // fixed by the standard), and the mapping to [0, 1) uses exact operations only.
    std::mt19937_64 reference;
    reference.discard(9999);
    EXPECT_EQ(reference(), 9981545732273789042ULL);
    RandomStream r(5489);
    std::mt19937_64 same(5489);
    EXPECT_EQ(r.uniform(), static_cast<double>(same() >> 11) * 0x1.0p-53);
    const Vec3 d = RandomStream(1).direction();
    EXPECT_NEAR(norm(d), 1.0, 1e-15);
}

TEST(RandomGas, SaysHowManyFitWhenTheRequestIsTooDense) {
    GasRequest q = periodic_request();
    q.count = 5000;
    q.radius_min = q.radius_max = 1e-3;
    q.attempts_per_sphere = 2000;
    try {
        place_random_gas(q);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("of 5000 spheres fit"), std::string::npos) << m;
        EXPECT_NE(m.find("solid fraction"), std::string::npos) << m;
    }
}

TEST(RandomGas, RefusesARegionNarrowerThanADiameter) {
    GasRequest q = periodic_request();
    q.box.reset();
    q.region_max = {0.02, 0.0015, 0.02};
    EXPECT_THROW(place_random_gas(q), InputError);
}

TEST(OverlapCheck, AgreesWithBruteForce) {
    // A dense random set in a box periodic along x only: find_overlap must report exactly
    // the first overlapping pair a brute-force scan finds (smallest second, then first).
    RandomStream random(3);
    const boundary::PeriodicBox box{{0, 0, 0}, {0.01, 0.01, 0.01}, {true, false, false}};
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Vec3> x;
        std::vector<double> r;
        for (int i = 0; i < 60; ++i) {
            x.push_back(
                {random.uniform(0, 0.01), random.uniform(0, 0.01), random.uniform(0, 0.01)});
            r.push_back(random.uniform(1e-4, 6e-4));
        }
        std::optional<Overlap> expected;
        for (std::size_t j = 1; j < x.size() && !expected; ++j)
            for (std::size_t i = 0; i < j && !expected; ++i) {
                Vec3 d = x[j] - x[i];
                d.x -= 0.01 * std::round(d.x / 0.01);
                const double o = r[i] + r[j] - norm(d);
                if (o > 1e-6 * std::min(r[i], r[j])) expected = Overlap{i, j, o};
            }
        const auto found = find_overlap(x, r, box);
        ASSERT_EQ(found.has_value(), expected.has_value()) << "trial " << trial;
        if (found) {
            EXPECT_EQ(found->first, expected->first);
            EXPECT_EQ(found->second, expected->second);
            EXPECT_NEAR(found->overlap, expected->overlap, 1e-15);
        }
    }
}

TEST(OverlapCheck, ForgivesPrintedRoundOffOnly) {
    const std::vector<Vec3> x{{0, 0, 0}, {2e-3 - 1e-13, 0, 0}};
    const std::vector<double> r{1e-3, 1e-3};
    EXPECT_FALSE(find_overlap(x, r, std::nullopt).has_value());
    const std::vector<Vec3> y{{0, 0, 0}, {2e-3 - 1e-8, 0, 0}};
    EXPECT_TRUE(find_overlap(y, r, std::nullopt).has_value());
}

}  // namespace
}  // namespace grainlab::prep
