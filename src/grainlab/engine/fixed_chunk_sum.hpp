#pragma once
// Sums over particles that come out the same for any number of threads: [0, n) is cut into
// chunks whose size depends on n alone, each chunk is summed in index order (by whichever
// thread), and the chunk sums are added in chunk order. Up to one chunk (n <= 1024) this is
// the plain serial sum.
#include <algorithm>
#include <array>
#include <cstddef>

namespace grainlab::engine {

inline constexpr std::size_t max_fixed_chunks = 256;

// The particles of one chunk for n particles (the last chunk shorter).
inline std::size_t fixed_chunk_length(std::size_t n) {
    constexpr std::size_t min_chunk = 1024;
    return std::max(min_chunk, (n + max_fixed_chunks - 1) / max_fixed_chunks);
}

// `term(i, sum)` adds particle i's terms to `sum`; Sum is a value type with += and a zero
// default.
template <class Sum, class Term>
Sum fixed_chunk_sum(std::size_t n, const Term& term) {
    constexpr std::size_t max_chunks = max_fixed_chunks;
    const std::size_t chunk = fixed_chunk_length(n);
    const std::size_t count = (n + chunk - 1) / chunk;
    std::array<Sum, max_chunks> partial{};
    // Static, as every particle and pair loop of the step: each thread keeps the same run of
    // particles from loop to loop (the pair loop's chunks are runs of whole cell layers in
    // storage order), so their data stays in its core's cache (docs/performance.md); who
    // sums a chunk never changes its sum.
#pragma omp parallel for schedule(static) if (count > 1)
    for (std::size_t c = 0; c < count; ++c) {
        Sum s{};
        const std::size_t end = std::min(n, (c + 1) * chunk);
        for (std::size_t i = c * chunk; i < end; ++i) term(i, s);
        partial[c] = s;
    }
    Sum total{};
    for (std::size_t c = 0; c < count; ++c) total += partial[c];
    return total;
}

}  // namespace grainlab::engine
