#pragma once
// The ranks of one `grainlab run` started by an MPI launcher (`mpirun -np R grainlab run ...`,
// docs/parallel-runs.md), and the few collectives the engine needs. A build without MPI, or a
// process not started by a launcher, is a team of one rank whose collectives do nothing.
//
// Every rank runs the same program on the same replicated state, so every rank calls the
// same collectives in the same order; only the pair loop's chunks are split between them
// (engine/chunk_share.hpp), and the motion at the chunks' ends goes to the neighbours alone.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace grainlab::parallel {

class RankTeam {
  public:
    // The team of this process: started by start(), one rank before that.
    static RankTeam& world();

    // Joins the launcher's job when the process was started by one (its environment says so:
    // OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE); otherwise, or without MPI built in, the
    // team stays one rank. Call first thing in main.
    static void start(int& argc, char**& argv);
    // Leaves the job (MPI_Finalize) after a normal end.
    static void finish();
    // Ends every rank of the job now with `status` (MPI_Abort): for a failure one rank met
    // alone, so that the others never wait for it.
    [[noreturn]] static void abort_all(int status);

    static bool built_with_mpi();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool root() const { return rank_ == 0; }
    bool alone() const { return size_ == 1; }
    // Ranks of this job on this machine (the share of its cores each may take).
    int ranks_on_this_node() const { return node_size_; }

    // In place: rank r's bytes [first[r], first[r + 1]) of `data` (first has size() + 1
    // entries, the same on every rank) become every rank's.
    void share_ranges(void* data, std::span<const std::size_t> first) const;
    // In place: rank r's bytes [begin[r], end[r]) of `data` (ranges that do not overlap, the
    // same on every rank) become every rank's.
    void share_pieces(void* data, std::span<const std::size_t> begin,
                      std::span<const std::size_t> end) const;
    // Every rank's `mine`, concatenated in rank order into `all`; `offsets` (size() + 1) where
    // each begins.
    void gather_all(std::span<const std::byte> mine, std::vector<std::byte>& all,
                    std::vector<std::size_t>& offsets) const;
    // Point to point: sends `to_previous` to rank `previous` and `to_next` to rank `next`,
    // and receives into `from_previous` and `from_next` what they sent this rank as their
    // next and previous (of exactly those sizes; `previous` and `next` may be one rank).
    // Only the ranks named exchange: every rank that calls it names ranks that name it.
    void exchange_with_neighbours(int previous, int next, std::span<const std::byte> to_previous,
                                  std::span<const std::byte> to_next,
                                  std::span<std::byte> from_previous,
                                  std::span<std::byte> from_next) const;
    // The largest of every rank's `value`.
    int max_of(int value) const;
    double max_of(double value) const;
    // In place, each of `values` the largest of every rank's (one exchange for them all).
    void max_of(std::span<double> values) const;
    // Waits until every rank is here.
    void barrier() const;

  private:
    int rank_ = 0, size_ = 1, node_size_ = 1;
    // Scratch of the collectives, kept so that a step allocates nothing.
    mutable std::vector<int> counts_, displacements_;
};

}  // namespace grainlab::parallel
