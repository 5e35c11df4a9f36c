// Fabric tensor (paper 002, eq 38), its principal values, the deviatoric fabric, and the
// coordination numbers Z and Z_m (Thornton 2000), on contact sets with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "grainlab/analysis/coordination_number.hpp"
#include "grainlab/analysis/fabric_tensor.hpp"
#include "grainlab/analysis/principal_values.hpp"

namespace grainlab::analysis {
namespace {

TEST(Fabric, ContactsAllAlongZHaveEigenvaluesOneZeroZero) {
    // Lengths and senses differ; only the orientation counts.
    const std::vector<Vec3> along_z{{0, 0, 1}, {0, 0, -2.5}, {0, 0, 1e-4}};
    const Fabric f = fabric(along_z);
    EXPECT_EQ(f.contacts, 3u);
    EXPECT_NEAR(f.eigenvalues[0], 1.0, 1e-15);
    EXPECT_NEAR(f.eigenvalues[1], 0.0, 1e-15);
    EXPECT_NEAR(f.eigenvalues[2], 0.0, 1e-15);
    EXPECT_NEAR(f.deviatoric, 1.0, 1e-15);
    EXPECT_NEAR(f.tensor[8], 1.0, 1e-15);
}

TEST(Fabric, AxisSetIsExactlyIsotropic) {
    const std::vector<Vec3> axes{{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const Fabric f = fabric(axes);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(f.eigenvalues[a], 1.0 / 3.0, 1e-15);
        for (int b = 0; b < 3; ++b)
            EXPECT_NEAR(f.tensor[3 * a + b], a == b ? 1.0 / 3.0 : 0.0, 1e-15);
    }
    EXPECT_NEAR(f.deviatoric, 0.0, 1e-15);
}

TEST(Fabric, UniformSphericalSetHasNearlyNoDeviator) {
    // 20000 directions on a Fibonacci spiral: uniform on the sphere to O(1/N).
    std::vector<Vec3> directions;
    const int n = 20000;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / n;
        const double r = std::sqrt(1.0 - z * z);
        directions.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
    }
    const Fabric f = fabric(directions);
    EXPECT_NEAR(f.tensor[0] + f.tensor[4] + f.tensor[8], 1.0, 1e-12);  // trace of a unit fabric
    EXPECT_LT(f.deviatoric, 1e-3);
}

TEST(Fabric, TwoDirectionSetMatchesTheHandEigenvalues) {
    // Half along x, half along (x + y)/sqrt 2: Phi = [[3/4, 1/4, 0], [1/4, 1/4, 0], [0, 0, 0]],
    // eigenvalues 1/2 +- sqrt(2)/4 and 0.
    const std::vector<Vec3> dirs{{1, 0, 0}, {1, 1, 0}, {-2, 0, 0}, {-1, -1, 0}};
    const Fabric f = fabric(dirs);
    EXPECT_NEAR(f.tensor[0], 0.75, 1e-15);
    EXPECT_NEAR(f.tensor[1], 0.25, 1e-15);
    EXPECT_NEAR(f.eigenvalues[0], 0.5 + std::sqrt(2.0) / 4.0, 1e-14);
    EXPECT_NEAR(f.eigenvalues[1], 0.5 - std::sqrt(2.0) / 4.0, 1e-14);
    EXPECT_NEAR(f.eigenvalues[2], 0.0, 1e-14);
    EXPECT_NEAR(f.deviatoric, 0.5 + std::sqrt(2.0) / 4.0, 1e-14);
}

TEST(Fabric, SlidingFabricUsesOnlySlidingContacts) {
    const std::vector<Vec3> dirs{{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    const std::vector<std::uint8_t> sliding{1, 0, 1, 0};
    ContactSet set;
    set.direction = dirs;
    set.sliding = sliding;
    const Fabric f = sliding_fabric(set);
    EXPECT_EQ(f.contacts, 2u);
    EXPECT_NEAR(f.deviatoric, 1.0, 1e-15);
    EXPECT_NEAR(fabric(dirs).deviatoric, 0.25, 1e-15);  // all four: diag(1/4, 1/4, 1/2)
    EXPECT_NEAR(sliding_fraction(sliding), 0.5, 1e-15);
}

TEST(Fabric, EigenvaluesDoNotDependOnRotationOrStorageOrder) {
    // An anisotropic set, rigidly rotated by 90 degrees about x (y -> z, z -> -y) and stored in
    // reverse order: same eigenvalues; the tensor's yy and zz entries swap.
    const std::vector<Vec3> dirs{
        {0.2, 0.1, 1.0}, {0.5, -0.3, 0.8}, {1.0, 0.0, 0.1}, {-0.4, 0.9, 0.3}, {0.0, 0.3, -1.0}};
    std::vector<Vec3> turned;
    for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) turned.push_back({it->x, -it->z, it->y});
    const Fabric a = fabric(dirs), b = fabric(turned);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.eigenvalues[k], b.eigenvalues[k], 1e-14);
    EXPECT_NEAR(a.tensor[4], b.tensor[8], 1e-15);
    EXPECT_NEAR(a.tensor[8], b.tensor[4], 1e-15);
}

TEST(PrincipalValues, RecoverTheEigenvaluesOfARotatedDiagonalTensor) {
    // T = R diag(3e5, 2e5, 1e5) R^T with R a rotation by 0.3 rad about (1, 2, 2)/3.
    const double d[3] = {3e5, 2e5, 1e5};
    const double c = std::cos(0.3), s = std::sin(0.3), k[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
    double r[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            const double cross =
                (a == b) ? 0.0 : (((b - a + 3) % 3 == 1) ? -1.0 : 1.0) * k[3 - a - b];
            r[a][b] = (a == b ? c : 0.0) + (1 - c) * k[a] * k[b] + s * cross;
        }
    Tensor3 t{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            for (int m = 0; m < 3; ++m) t[3 * a + b] += r[a][m] * d[m] * r[b][m];
    const auto values = principal_values(t);
    EXPECT_NEAR(values[0], 3e5, 1e-9);
    EXPECT_NEAR(values[1], 2e5, 1e-9);
    EXPECT_NEAR(values[2], 1e5, 1e-9);
}

TEST(PrincipalValues, RepeatedEigenvaluesAndDiagonalTensors) {
    const auto diag = principal_values({1.0, 0, 0, 0, 5.0, 0, 0, 0, 3.0});
    EXPECT_DOUBLE_EQ(diag[0], 5.0);
    EXPECT_DOUBLE_EQ(diag[1], 3.0);
    EXPECT_DOUBLE_EQ(diag[2], 1.0);
    // [[2, 1, 0], [1, 2, 0], [0, 0, 1]]: eigenvalues 3, 1, 1.
    const auto repeated = principal_values({2.0, 1.0, 0, 1.0, 2.0, 0, 0, 0, 1.0});
    EXPECT_NEAR(repeated[0], 3.0, 1e-14);
    EXPECT_NEAR(repeated[1], 1.0, 1e-7);  // a double root: sqrt(eps) accuracy
    EXPECT_NEAR(repeated[2], 1.0, 1e-7);
}

TEST(Coordination, ZAndMechanicalZFromContactCounts) {
    // Six particles, five contacts: 1-2, 2-3, 3-4, 4-2, 4-5; particle 0 has none.
    const std::vector<std::pair<std::size_t, std::size_t>> pairs{
        {1, 2}, {2, 3}, {3, 4}, {4, 2}, {4, 5}};
    const std::vector<std::uint32_t> counts = contacts_per_particle(pairs, 6);
    EXPECT_EQ(counts, (std::vector<std::uint32_t>{0, 1, 3, 2, 3, 1}));
    const CoordinationNumbers c = coordination_numbers(counts);
    EXPECT_EQ(c.contacts, 5u);
    EXPECT_EQ(c.without_contact, 1u);
    EXPECT_EQ(c.with_one_contact, 2u);
    EXPECT_NEAR(c.coordination, 10.0 / 6.0, 1e-15);            // 2 Nc / Np
    EXPECT_NEAR(c.mechanical_coordination, 8.0 / 3.0, 1e-15);  // (10 - 2) / (6 - 1 - 2)
}

TEST(Coordination, RejectsInconsistentCounts) {
    EXPECT_THROW(coordination_numbers(std::vector<std::uint32_t>{1, 2}), std::invalid_argument);
    const std::vector<std::pair<std::size_t, std::size_t>> outside{{0, 7}};
    EXPECT_THROW(contacts_per_particle(outside, 3), std::invalid_argument);
    const CoordinationNumbers none = coordination_numbers(std::vector<std::uint32_t>{});
    EXPECT_EQ(none.coordination, 0.0);
    EXPECT_EQ(none.mechanical_coordination, 0.0);
}

// In the plane the deviatoric fabric is of the plane's two eigenvalues: contacts along x and y
// alike are isotropic there (0, where the 3D measure, against the empty z, says 1/2), a
// triangular lattice's three directions too, and contacts all along x give 1.
TEST(Fabric, ThePlanesDeviatoricIsOfItsTwoEigenvalues) {
    const std::vector<Vec3> square{{1, 0, 0}, {0, 1, 0}};
    EXPECT_NEAR(planar_deviatoric(fabric(square)), 0.0, 1e-15);
    EXPECT_NEAR(fabric(square).deviatoric, 0.5, 1e-15);
    const double s = std::sqrt(3.0) / 2.0;
    const std::vector<Vec3> triangular{{1, 0, 0}, {0.5, s, 0}, {-0.5, s, 0}};
    EXPECT_NEAR(planar_deviatoric(fabric(triangular)), 0.0, 1e-15);
    const std::vector<Vec3> aligned{{1, 0, 0}, {-1, 0, 0}};
    EXPECT_NEAR(planar_deviatoric(fabric(aligned)), 1.0, 1e-15);
}

}  // namespace
}  // namespace grainlab::analysis
