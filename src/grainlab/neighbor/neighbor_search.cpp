#include "grainlab/neighbor/neighbor_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

#include "grainlab/core/errors.hpp"
#include "grainlab/neighbor/cell_size.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace grainlab::neighbor {

namespace {
// The deformation gradient of the cell since the last build, F = H H_ref^-1, upper
// triangular like both: diagonal l_a / l_ref,a, off-diagonal from back substitution.
struct CellMap {
    Vec3 diagonal{1.0, 1.0, 1.0};
    Vec3 upper;  // F_xy, F_xz, F_yz

    Vec3 apply(const Vec3& r) const {
        return {r.x * diagonal.x + upper.x * r.y + upper.y * r.z, r.y * diagonal.y + upper.z * r.z,
                r.z * diagonal.z};
    }
    // A bound on the spectral norm of F - I, sqrt(|F - I|_1 |F - I|_inf): the largest change
    // of a vector's length per unit length (|s_a - 1| exactly for a diagonal F).
    double change() const {
        const Vec3 d{diagonal.x - 1.0, diagonal.y - 1.0, diagonal.z - 1.0};
        if (upper == Vec3{}) return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
        const double column = std::max({std::abs(d.x), std::abs(upper.x) + std::abs(d.y),
                                        std::abs(upper.y) + std::abs(upper.z) + std::abs(d.z)});
        const double row = std::max({std::abs(d.x) + std::abs(upper.x) + std::abs(upper.y),
                                     std::abs(d.y) + std::abs(upper.z), std::abs(d.z)});
        return std::sqrt(column * row);
    }
};

CellMap cell_map(const boundary::PeriodicBox& box, const Vec3& lengths, const Vec3& tilt) {
    CellMap f;
    for (int a = 0; a < 3; ++a) f.diagonal[a] = box.length[a] / lengths[a];
    if (box.tilt == Vec3{} && tilt == Vec3{}) return f;
    // F H_ref = H column by column: F_xy ly_ref + Fxx xy_ref = xy, and so on.
    f.upper.x = (box.tilt.x - f.diagonal.x * tilt.x) / lengths.y;
    f.upper.z = (box.tilt.z - f.diagonal.y * tilt.z) / lengths.z;
    f.upper.y = (box.tilt.y - f.diagonal.x * tilt.y - f.upper.x * tilt.z) / lengths.z;
    return f;
}
}  // namespace

NeighborSearch::NeighborSearch(double skin, std::uint32_t block_pairs)
    : skin_(skin), block_pairs_(block_pairs) {
    if (block_pairs < 1 || block_pairs > PairChunks::max_block_pairs)
        throw InputError(fmt::format("{} pairs per history block: the pools take 1 to {}",
                                     block_pairs, PairChunks::max_block_pairs));
}

bool NeighborSearch::needs_rebuild(const ParticleStore& particles,
                                   const std::optional<boundary::PeriodicBox>& box,
                                   double wall_move, double radius_growth) const {
    return needs_rebuild_after(largest_move2(particles, box, 0, particles.size()), box, wall_move,
                               radius_growth);
}

double NeighborSearch::largest_move2(const ParticleStore& particles,
                                     const std::optional<boundary::PeriodicBox>& box,
                                     std::size_t begin, std::size_t end) const {
    if (reference_positions_.size() != particles.size())
        return std::numeric_limits<double>::infinity();
    CellMap map;
    if (box) map = cell_map(*box, reference_lengths_, reference_tilt_);
    double particle_move2 = 0.0;
    // A maximum is exact in any order, so these loops are parallel as they stand.
    if (!box || map.change() == 0.0) {
#pragma omp parallel for schedule(static) \
    reduction(max                                \
              : particle_move2) if (end - begin > 4096)
        for (std::size_t i = begin; i < end; ++i)
            particle_move2 =
                std::max(particle_move2, norm2(particles.position[i] - reference_positions_[i]));
    } else {
        const Vec3 o = box->origin;
#pragma omp parallel for schedule(static) \
    reduction(max                                \
              : particle_move2) if (end - begin > 4096)
        for (std::size_t i = begin; i < end; ++i) {
            const Vec3 mapped = o + map.apply(reference_positions_[i] - o);
            particle_move2 = std::max(particle_move2, norm2(particles.position[i] - mapped));
        }
    }
    return particle_move2;
}

bool NeighborSearch::needs_rebuild_after(double largest_move2,
                                         const std::optional<boundary::PeriodicBox>& box,
                                         double wall_move, double radius_growth) const {
    if (!std::isfinite(largest_move2)) return true;
    const double stretch_change =
        box ? cell_map(*box, reference_lengths_, reference_tilt_).change() : 0.0;
    // The reference positions are rounded by at most error(), and F stretches that rounding
    // by at most 1 + |F - I|.
    const double rounding = reference_positions_.error() * (1.0 + stretch_change);
    const double particle_move = std::sqrt(largest_move2) + rounding + radius_growth;
    if (2.0 * particle_move + (cutoff_ + 2.0 * radius_growth) * stretch_change > skin_) return true;
    return particle_move + wall_move > skin_;
}

void NeighborSearch::sort_by_cell(ParticleStore& particles,
                                  const std::optional<boundary::PeriodicBox>& box) {
    const std::size_t n = particles.size();
    if (box)
        for (std::size_t i = 0; i < n; ++i) {
            Vec3& x = particles.position[i];
            x = box->wrap(x);
            // A coordinate too large for the wrap to bring back (a blow-up: 1e300 m less a
            // multiple of a millimetre cell is not exact) would code images that are not the
            // neighbouring ones: diagnose it here rather than list garbage.
            const Vec3 f = box->fractional(x - box->origin);
            for (int a = 0; a < 3; ++a)
                if (box->periodic[a] && !(f[a] > -1e-6 && f[a] < 1.0 + 1e-6))
                    throw NumericalError(fmt::format(
                        "particle {} is at ({:.6g}, {:.6g}, {:.6g}) m, beyond what its periodic "
                        "cell can wrap: its motion blew up (speed {:.6g} m/s)",
                        particles.id[i], x.x, x.y, x.z, norm(particles.velocity[i])));
        }
    const double r_max =
        n ? *std::max_element(particles.radius.begin(), particles.radius.end()) : 0.0;
    const double cutoff = std::max(2.0 * r_max + skin_, 1e-300);
    cutoff_ = cutoff;
    cell_target_ = std::max(2.0 * grid_radius(particles.radius) + skin_, 1e-300);
    if (box)
        for (int a = 0; a < 3; ++a)
            if (box->periodic[a] && !(box->perpendicular_width(a) > 2.0 * cutoff))
                throw NumericalError(fmt::format(
                    "the periodic cell shrank to {:.6g} m along {}, below twice the largest "
                    "diameter plus the skin ({:.6g} m)",
                    box->perpendicular_width(a), "xyz"[a], 2.0 * cutoff));

    // The grid is laid in grid coordinates: Cartesian, except along the periodic axes of a
    // tilted cell, where it is the fractional coordinate times the perpendicular width. Two
    // points closer than d then differ by at most d in every grid coordinate (the reciprocal
    // vector of axis a has length 1 / width_a), so neighbouring cells hold every pair in
    // reach. A tilt joins periodic axes only, so a non-periodic axis stays Cartesian.
    const bool tilted = box && box->tilted();
    Vec3 width;
    if (tilted)
        for (int a = 0; a < 3; ++a) width[a] = box->perpendicular_width(a);
    auto grid_point = [&](const Vec3& x) {
        if (!tilted) return x;
        const Vec3 s = box->fractional(x - box->origin);
        Vec3 u = x;
        for (int a = 0; a < 3; ++a)
            if (box->periodic[a]) u[a] = box->origin[a] + s[a] * width[a];
        return u;
    };
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    if (n) lo = hi = particles.position[0];
    for (const Vec3& x : particles.position)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], x[a]);
            hi[a] = std::max(hi[a], x[a]);
        }
    // A sparse gas in a large box must not allocate a huge grid: each axis is capped at the
    // limit and the longest axis coarsened until the product is below it. The product is
    // compared in floating point: three axes of 2^30 cells would wrap a 64-bit count to 0.
    const std::size_t cell_limit = 4 * n + 64;
    const int axis_limit = int(std::min<std::size_t>(cell_limit, std::size_t(1) << 30));
    double extent[3];
    for (int a = 0; a < 3; ++a) {
        const bool periodic = box && box->periodic[a];
        lower_[a] = periodic ? box->origin[a] : lo[a];
        extent[a] = periodic ? (tilted ? width[a] : box->length[a]) : hi[a] - lo[a];
        cells_[a] = clamped_cells(std::floor(extent[a] / cell_target_), 1, axis_limit);
    }
    auto total = [&] { return std::size_t(cells_[0]) * cells_[1] * cells_[2]; };
    while (double(cells_[0]) * cells_[1] * cells_[2] > double(cell_limit)) {
        int a = int(std::max_element(cells_, cells_ + 3) - cells_);
        cells_[a] = std::max(1, cells_[a] / 2);
    }
    for (int a = 0; a < 3; ++a) {
        // A periodic axis with fewer than three cells is searched as one cell by nearest image.
        if (box && box->periodic[a] && cells_[a] < 3) cells_[a] = 1;
        cell_size_[a] = extent[a] > 0.0 ? extent[a] / cells_[a] : cell_target_;
    }

    std::vector<std::uint32_t> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
        int c[3];
        const Vec3 u = grid_point(particles.position[i]);
        for (int a = 0; a < 3; ++a) {
            c[a] = clamped_cells(std::floor((u[a] - lower_[a]) / cell_size_[a]), 0, cells_[a] - 1);
        }
        cell_of[i] = static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
    }
    // Counting sort by cell: stable, so equal cells keep their previous relative order.
    cell_start_.assign(total() + 1, 0);
    for (std::uint32_t c : cell_of) ++cell_start_[c + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    std::vector<std::size_t> order(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = i;
    particles.permute(order);
}

namespace {
// The rows of a freshly built list (no history yet) from the found (first body, partner)
// words: a stable counting sort by first body, the order the force loop's chunks need
// (pair_chunks.hpp; a search of one cell reach already finds the pairs in that order), then
// the row offsets.
void store_rows(PairContacts& pairs, std::span<const std::uint32_t> found,
                std::size_t particles) {
    const std::size_t listed = found.size() / 2;
    std::vector<std::uint32_t>& start = pairs.row_start;
    start.assign(particles + 1, 0);
    bool sorted = true;
    for (std::size_t k = 0; k < listed; ++k) {
        ++start[found[2 * k] + 1];
        sorted = sorted && (k == 0 || found[2 * k - 2] <= found[2 * k]);
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    pairs.partner.resize(listed);
    if (sorted) {
        for (std::size_t k = 0; k < listed; ++k) pairs.partner[k] = found[2 * k + 1];
    } else {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < listed; ++k)
            pairs.partner[fill[found[2 * k]]++] = found[2 * k + 1];
    }
    pairs.history_slot.assign(listed, PairContacts::no_slot);
}

// The threads a search may use (1 without OpenMP).
std::size_t search_threads() {
#ifdef _OPENMP
    return static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
#else
    return 1;
#endif
}
}  // namespace

void NeighborSearch::classify_searches(const ParticleStore& particles) {
    const std::size_t n = particles.size();
    if (n > max_listed_particles)
        throw InputError(fmt::format(
            "{} particles: the pair list indexes at most {} (27 bits, the image code takes the "
            "other 5 of each pair's 32-bit partner word, neighbor/packed_partner.hpp)",
            n, max_listed_particles));
    // Search class of each particle: how many cells its search reaches along each axis. A
    // particle within the cell's design radius reaches one cell; a larger one as many as its
    // reach 2 r + skin needs (wide gradings, cell_size.hpp).
    double smallest_cell = cell_size_[0];
    for (int a = 1; a < 3; ++a) smallest_cell = std::min(smallest_cell, cell_size_[a]);
    search_class_.assign(n, 1);
    max_search_class_ = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const double reach = 2.0 * particles.radius[i] + skin_;
        if (reach <= cell_target_) continue;
        search_class_[i] = clamped_cells(std::ceil(reach / smallest_cell), 1, 1 << 30);
        max_search_class_ = std::max(max_search_class_, search_class_[i]);
    }
}

std::size_t NeighborSearch::part_cell(std::size_t cell_begin, std::size_t cell_end,
                                      std::size_t part, std::size_t parts) const {
    if (part >= parts) return cell_end;
    const std::size_t first = cell_start_[cell_begin], last = cell_start_[cell_end];
    const std::size_t particle = first + (last - first) * part / parts;
    // The first cell whose particles begin at or after that one.
    const auto at = std::lower_bound(cell_start_.begin() + static_cast<std::ptrdiff_t>(cell_begin),
                                     cell_start_.begin() + static_cast<std::ptrdiff_t>(cell_end),
                                     static_cast<std::uint32_t>(particle));
    return static_cast<std::size_t>(at - cell_start_.begin());
}

std::vector<std::uint32_t> NeighborSearch::search_part(
    const ParticleStore& particles, const std::optional<boundary::PeriodicBox>& box,
    std::size_t part, std::size_t parts) const {
    const std::size_t cells = cell_start_.size() - 1;
    const std::size_t begin = part_cell(0, cells, part, parts),
                      end = part_cell(0, cells, part + 1, parts);
    // A few pieces per thread, taken as threads come free; their pairs are joined in piece
    // order, the order of one thread's search.
    const std::size_t threads = particles.size() > 4096 ? search_threads() : 1;
    const std::size_t pieces = threads > 1 ? 4 * threads : 1;
    std::vector<std::vector<std::uint32_t>> found(pieces);
    const std::ptrdiff_t piece_count = static_cast<std::ptrdiff_t>(pieces);
#pragma omp parallel for schedule(dynamic) if (pieces > 1)
    for (std::ptrdiff_t piece = 0; piece < piece_count; ++piece) {
        const std::size_t q = static_cast<std::size_t>(piece);
        search_cells(particles, box, part_cell(begin, end, q, pieces),
                     part_cell(begin, end, q + 1, pieces), found[q]);
    }
    if (pieces == 1) return std::move(found[0]);
    std::size_t words = 0;
    for (const auto& f : found) words += f.size();
    std::vector<std::uint32_t> all;
    all.reserve(words);
    for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
    return all;
}

void NeighborSearch::search_cells(const ParticleStore& particles,
                                  const std::optional<boundary::PeriodicBox>& box,
                                  std::size_t cell_begin, std::size_t cell_end,
                                  std::vector<std::uint32_t>& found) const {
    const bool uniform = max_search_class_ == 1;
    const std::vector<int>& search_class = search_class_;
    // The cells along one axis within `reach` of `home`, each once.
    std::array<std::vector<int>, 3> axis_cells;
    auto list_axis_cells = [&](int a, int home, int reach) {
        std::vector<int>& out = axis_cells[a];
        out.clear();
        const bool periodic = box && box->periodic[a];
        if (cells_[a] == 1) {
            out.push_back(0);
        } else if (periodic && 2 * reach + 1 > cells_[a]) {
            for (int c = 0; c < cells_[a]; ++c) out.push_back(c);
        } else if (!periodic) {
            // Only the cells that exist: a particle far larger than the grid (up to 2^30
            // cells of reach) must not walk its whole reach.
            const int last = std::min(cells_[a] - 1, home + reach);
            for (int c = std::max(0, home - reach); c <= last; ++c) out.push_back(c);
        } else {
            for (int o = -reach; o <= reach; ++o) out.push_back((home + o + cells_[a]) % cells_[a]);
        }
    };

    // Home cells in their numbering, x fastest, z slowest.
    for (std::size_t home = cell_begin; home < cell_end; ++home) {
        const int cx = static_cast<int>(home % static_cast<std::size_t>(cells_[0]));
        const int cy = static_cast<int>(home / static_cast<std::size_t>(cells_[0]) %
                                        static_cast<std::size_t>(cells_[1]));
        const int cz = static_cast<int>(home / (static_cast<std::size_t>(cells_[0]) *
                                                static_cast<std::size_t>(cells_[1])));
        for (std::uint32_t i = cell_start_[home]; i < cell_start_[home + 1]; ++i) {
            const double ri = particles.radius[i];
            const int class_i = search_class[i];
            list_axis_cells(0, cx, class_i);
            list_axis_cells(1, cy, class_i);
            list_axis_cells(2, cz, class_i);
            for (int oz : axis_cells[2])
                for (int oy : axis_cells[1])
                    for (int ox : axis_cells[0]) {
                        const int other = (oz * cells_[1] + oy) * cells_[0] + ox;
                        // Each pair is listed once, by the particle of the higher class (its
                        // search covers the other), else by the lower index.
                        const std::uint32_t from =
                            uniform ? std::max(cell_start_[other], i + 1) : cell_start_[other];
                        for (std::uint32_t j = from; j < cell_start_[other + 1]; ++j) {
                            if (!uniform && (search_class[j] > class_i ||
                                             (search_class[j] == class_i && j <= i)))
                                continue;
                            // Stored as (lower index, higher index), as a uniform search
                            // finds them.
                            const std::uint32_t lo = std::min(i, j), hi = std::max(i, j);
                            Vec3 d;
                            boundary::ImageCode code = boundary::no_image;
                            if (box)
                                code = box->nearest_image(particles.position[lo],
                                                          particles.position[hi], d);
                            else
                                d = particles.position[hi] - particles.position[lo];
                            const double reach_ij = ri + particles.radius[j] + skin_;
                            if (norm2(d) < reach_ij * reach_ij) {
                                found.push_back(lo);
                                found.push_back(pack_partner(hi, code));
                            }
                        }
                    }
        }
    }
}

void NeighborSearch::build_chunks(PairContacts& pairs) const {
    pairs.chunks.first_body.clear();
    if (pairs.size() == 0) return;
    // Layers across z (cells are numbered x fastest, z slowest), or across y when the grid is
    // one layer thick in z (a 2D sample, or a flat one), whose rows of cells are then the
    // contiguous runs.
    const bool flat = cells_[2] == 1;
    const std::size_t layers = static_cast<std::size_t>(flat ? cells_[1] : cells_[2]);
    const std::size_t cells_per_layer =
        static_cast<std::size_t>(cells_[0]) * (flat ? 1 : static_cast<std::size_t>(cells_[1]));
    // Slabs as thin as the widest search allows. Fewer than 12 (a small sample, where two
    // threads gain little): one chunk, run serially, every sum in list order. Otherwise one
    // chunk per slab when some 3 <= colours <= 8 divides their number into an
    // even number of chunks per colour (two threads then share every colour evenly), else
    // three colours over a multiple of three chunks.
    const std::size_t slabs = layers / static_cast<std::size_t>(max_search_class_);
    std::size_t count = 1, colours = 1;
    constexpr std::size_t min_parallel_slabs = 12;
    if (slabs >= min_parallel_slabs) {
        count = 3 * (slabs / 3);
        colours = 3;
        for (std::size_t k = 3; k <= 8; ++k)
            if (slabs % k == 0 && (slabs / k) % 2 == 0) {
                count = slabs;
                colours = k;
                break;
            }
    }
    std::vector<std::uint32_t> particle_start(count + 1);
    for (std::size_t c = 0; c < count; ++c)
        particle_start[c] = cell_start_[c * layers / count * cells_per_layer];
    particle_start[count] = cell_start_.back();

    // Every pair must join neighbouring chunks (see pair_chunks.hpp); a grid that does not
    // give that order falls back to one chunk.
    std::vector<std::uint32_t> chunk_of(particle_start[count]);
    for (std::size_t c = 0; c < count; ++c)
        std::fill(chunk_of.begin() + particle_start[c], chunk_of.begin() + particle_start[c + 1],
                  static_cast<std::uint32_t>(c));
    for (std::uint32_t i = 0; i < pairs.rows() && count > 1; ++i)
        for (std::size_t k = pairs.row_start[i]; k < pairs.row_start[i + 1]; ++k) {
            const std::size_t a = chunk_of[i], b = chunk_of[pairs.second(k)];
            const std::size_t apart = std::min((a + count - b) % count, (b + count - a) % count);
            if (apart > 1) count = 1;
        }
    if (count == 1) {
        particle_start = {0, particle_start.back()};
        colours = 1;
    }
    pairs.chunks.colours = colours;
    pairs.chunks.first_body = std::move(particle_start);
}

void NeighborSearch::rebuild(ParticleStore& particles,
                             const std::optional<boundary::PeriodicBox>& box, PairContacts& pairs) {
    begin_build(particles, box, pairs);
    list_pairs(particles, search_part(particles, box, 0, 1), pairs);
    carry_histories(particles, box, pairs, [](std::size_t) { return true; });
}

void NeighborSearch::begin_build(ParticleStore& particles,
                                 const std::optional<boundary::PeriodicBox>& box,
                                 const PairContacts& pairs) {
    saved_histories_.save(particles, pairs);
    sort_by_cell(particles, box);
    classify_searches(particles);
}

void NeighborSearch::list_pairs(const ParticleStore& particles,
                                std::span<const std::uint32_t> found, PairContacts& pairs) {
    pairs.clear();
    store_rows(pairs, found, particles.size());
    pairs.shrink_to_fit();
    build_chunks(pairs);
    pairs.cut_blocks(block_pairs_);
}

void NeighborSearch::carry_histories(const ParticleStore& particles,
                                     const std::optional<boundary::PeriodicBox>& box,
                                     PairContacts& pairs,
                                     const std::function<bool(std::size_t)>& carries) {
    saved_histories_.carry(particles, box, pairs, carries);
    reference_positions_.store(particles.position);
    // The cell grid is needed again only at the next build, which recomputes it.
    std::vector<std::uint32_t>().swap(cell_start_);
    std::vector<int>().swap(search_class_);
    if (box) {
        reference_lengths_ = box->length;
        reference_tilt_ = box->tilt;
    }
    ++builds_;
}

std::size_t NeighborSearch::bytes() const {
    return reference_positions_.bytes() + cell_start_.capacity() * sizeof(std::uint32_t);
}

}  // namespace grainlab::neighbor
