#include "grainlab/parallel/rank_team.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <type_traits>

#ifdef GRAINLAB_WITH_MPI
#include <mpi.h>
#endif

namespace grainlab::parallel {

namespace {
RankTeam team;
[[maybe_unused]] bool joined = false;

bool started_by_launcher() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
        if (std::getenv(name)) return true;
    return false;
}

#ifdef GRAINLAB_WITH_MPI
int as_count(std::size_t bytes) {
    if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("a message between ranks beyond 2 GiB");
    return static_cast<int>(bytes);
}
#endif
}  // namespace

RankTeam& RankTeam::world() { return team; }

bool RankTeam::built_with_mpi() {
#ifdef GRAINLAB_WITH_MPI
    return true;
#else
    return false;
#endif
}

// The engine's threads call no MPI function: the team's collectives run between the
// parallel loops, on the main thread (MPI_THREAD_FUNNELED).
void RankTeam::start([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef GRAINLAB_WITH_MPI
    if (!started_by_launcher()) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    joined = true;
    if (provided < MPI_THREAD_FUNNELED) {
        std::fprintf(stderr,
                     "grainlab: error: the MPI library offers no thread support "
                     "(MPI_THREAD_FUNNELED), which the engine's threads need\n");
        abort_all(2);
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &team.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &team.size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, team.rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &team.node_size_);
    MPI_Comm_free(&node);
#else
    // Without MPI a launcher's processes would each run alone, into the same folder.
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (!size) size = std::getenv("PMI_SIZE");
    if (started_by_launcher() && size && std::atoi(size) > 1) {
        std::fprintf(stderr,
                     "grainlab: error: started by an MPI launcher with %s ranks, but "
                     "this grainlab is built without MPI (install libopenmpi-dev and "
                     "build again)\n",
                     size);
        std::exit(2);
    }
#endif
}

void RankTeam::finish() {
#ifdef GRAINLAB_WITH_MPI
    if (joined) MPI_Finalize();
    joined = false;
#endif
}

void RankTeam::abort_all(int status) {
#ifdef GRAINLAB_WITH_MPI
    if (joined) MPI_Abort(MPI_COMM_WORLD, status);
#endif
    std::exit(status);
}

void RankTeam::share_ranges(void* data, std::span<const std::size_t> first) const {
    // Rank r's range is the piece [first[r], first[r + 1]).
    const auto ranks = static_cast<std::size_t>(size_);
    share_pieces(data, first.first(ranks), first.subspan(1, ranks));
}

void RankTeam::share_pieces([[maybe_unused]] void* data,
                            [[maybe_unused]] std::span<const std::size_t> begin,
                            [[maybe_unused]] std::span<const std::size_t> end) const {
#ifdef GRAINLAB_WITH_MPI
    if (size_ == 1) return;
    counts_.resize(size_);
    displacements_.resize(size_);
    for (int r = 0; r < size_; ++r) {
        counts_[r] = as_count(end[r] - begin[r]);
        displacements_[r] = as_count(begin[r]);
    }
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_BYTE, data, counts_.data(), displacements_.data(), MPI_BYTE,
                   MPI_COMM_WORLD);
#endif
}

void RankTeam::gather_all(std::span<const std::byte> mine, std::vector<std::byte>& all,
                          std::vector<std::size_t>& offsets) const {
    offsets.assign(static_cast<std::size_t>(size_) + 1, 0);
    if (size_ == 1) {
        all.assign(mine.begin(), mine.end());
        offsets[1] = mine.size();
        return;
    }
#ifdef GRAINLAB_WITH_MPI
    const int count = as_count(mine.size());
    counts_.resize(size_);
    displacements_.resize(size_);
    MPI_Allgather(&count, 1, MPI_INT, counts_.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 0; r < size_; ++r) {
        offsets[r + 1] = offsets[r] + static_cast<std::size_t>(counts_[r]);
        displacements_[r] = as_count(offsets[r]);
    }
    all.resize(offsets.back());
    MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts_.data(), displacements_.data(),
                   MPI_BYTE, MPI_COMM_WORLD);
#endif
}

void RankTeam::exchange_with_neighbours([[maybe_unused]] int previous, [[maybe_unused]] int next,
                                        [[maybe_unused]] std::span<const std::byte> to_previous,
                                        [[maybe_unused]] std::span<const std::byte> to_next,
                                        [[maybe_unused]] std::span<std::byte> from_previous,
                                        [[maybe_unused]] std::span<std::byte> from_next) const {
#ifdef GRAINLAB_WITH_MPI
    if (size_ == 1) return;
    // Tag 0 travels to the previous rank, tag 1 to the next: two messages between the same
    // two ranks (two owners, each the other's previous and next) keep their directions.
    MPI_Request requests[4];
    MPI_Irecv(from_previous.data(), as_count(from_previous.size()), MPI_BYTE, previous, 1,
              MPI_COMM_WORLD, &requests[0]);
    MPI_Irecv(from_next.data(), as_count(from_next.size()), MPI_BYTE, next, 0, MPI_COMM_WORLD,
              &requests[1]);
    MPI_Isend(to_previous.data(), as_count(to_previous.size()), MPI_BYTE, previous, 0,
              MPI_COMM_WORLD, &requests[2]);
    MPI_Isend(to_next.data(), as_count(to_next.size()), MPI_BYTE, next, 1, MPI_COMM_WORLD,
              &requests[3]);
    MPI_Waitall(4, requests, MPI_STATUSES_IGNORE);
#endif
}

namespace {
// The largest of every rank's `value` (int or double).
template <class T>
T largest_of_ranks(T value, [[maybe_unused]] int ranks) {
#ifdef GRAINLAB_WITH_MPI
    if (ranks > 1) {
        T largest = value;
        MPI_Allreduce(&value, &largest, 1, std::is_same_v<T, int> ? MPI_INT : MPI_DOUBLE, MPI_MAX,
                      MPI_COMM_WORLD);
        return largest;
    }
#endif
    return value;
}
}  // namespace

int RankTeam::max_of(int value) const { return largest_of_ranks(value, size_); }

double RankTeam::max_of(double value) const { return largest_of_ranks(value, size_); }

void RankTeam::max_of(std::span<double> values) const {
#ifdef GRAINLAB_WITH_MPI
    if (size_ > 1 && !values.empty())
        MPI_Allreduce(MPI_IN_PLACE, values.data(), as_count(values.size()), MPI_DOUBLE, MPI_MAX,
                      MPI_COMM_WORLD);
#else
    (void)values;
#endif
}

void RankTeam::barrier() const {
#ifdef GRAINLAB_WITH_MPI
    if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

}  // namespace grainlab::parallel
