// The build rounds every product before the sum (CMakeLists.txt: -ffp-contract=off),
// so that a run gives the same bits whatever instruction set the build targets. With FMA
// contraction a*b + c would round once; here the two are told apart by a case where the
// product's rounding is visible.
#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Rounding, MultiplyAndAddAreRoundedSeparately) {
    // a*a = 1 + 2^-26 + 2^-54 exactly; rounded to double it loses the 2^-54.
    volatile double a_in = 1.0 + 0x1p-27, c_in = -(1.0 + 0x1p-26);
    const double a = a_in, c = c_in;
    const double separate = a * a + c;   // the product rounds first: exactly 0
    const double fused = std::fma(a, a, c);  // one rounding: 2^-54
    EXPECT_EQ(fused, 0x1p-54);
    EXPECT_EQ(separate, 0.0) << "the compiler fused a multiply and an add into an FMA";
}

}  // namespace
