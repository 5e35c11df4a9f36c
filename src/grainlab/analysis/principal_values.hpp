#pragma once
// Eigenvalues of the symmetric part of a 3x3 tensor stored row-major (index 3a + b), as
// StressTensor and the fabric tensor are: principal stresses, principal fabric values.
// Closed form (trigonometric solution of the characteristic cubic, Smith 1961), sorted
// from the largest to the smallest.
#include <array>

namespace grainlab::analysis {

using Tensor3 = std::array<double, 9>;

std::array<double, 3> principal_values(const Tensor3& t);

}  // namespace grainlab::analysis
