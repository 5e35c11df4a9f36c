#pragma once
// Where the ranks of `mpirun -np R grainlab run` (parallel/rank_team.hpp) write. Every rank
// runs the whole program on the same state, so the first alone writes OUTDIR; the others
// compute the same files and discard them (io::AtomicFile::discard_all), keep their folder
// work (locks, clean-ups) to a private scratch folder that is removed at the end, and print
// nothing (their standard output and error go to /dev/null: every message is the first
// rank's too). A resumed run's files are copied to the scratch folder first, for those
// ranks to read, before the first rank changes anything.
#include <filesystem>
#include <ostream>

#include "grainlab/parallel/rank_team.hpp"

namespace grainlab::lab {

class RankOutputs {
  public:
    RankOutputs(const parallel::RankTeam& team, std::filesystem::path outdir, bool resuming);
    RankOutputs(const RankOutputs&) = delete;
    RankOutputs& operator=(const RankOutputs&) = delete;
    ~RankOutputs();

    // The folder this rank runs in: OUTDIR on the first rank.
    const std::filesystem::path& folder() const { return folder_; }
    // The log of this rank: `log` on the first rank, a stream that keeps nothing elsewhere.
    std::ostream& log(std::ostream& log) const;
    bool writes() const { return !scratch_; }

  private:
    std::filesystem::path folder_;
    bool scratch_ = false;
};

}  // namespace grainlab::lab
