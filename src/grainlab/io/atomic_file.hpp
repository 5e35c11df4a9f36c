#pragma once
// An output file that never looks complete unless it is: it is written as NAME.partial and
// renamed to NAME by commit(). If the run fails first, NAME.partial stays behind (useful for
// a post-mortem) and NAME does not exist; a write that fails (a full disk) removes it, so
// that the failed run's summary has room, and throws OutputError with the system's reason.
#include <filesystem>
#include <fstream>

namespace grainlab::io {

class AtomicFile {
  public:
    explicit AtomicFile(std::filesystem::path path);  // throws OutputError
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // From now on every AtomicFile of this process writes nothing: the ranks of a run but
    // the first compute what it writes (lab/rank_outputs.hpp).
    static void discard_all();

    std::ostream& stream() { return discarding_ ? discarded() : out_; }
    const std::filesystem::path& path() const { return path_; }

    // Throws OutputError once a write to the stream has failed (a file written for a long
    // time, a stage's series, checks after each row, so a full disk stops the run early).
    void check();
    // Flushes, closes and renames NAME.partial to NAME; throws OutputError on failure.
    void commit();

  private:
    [[noreturn]] void fail(const char* what, int error_number);
    static std::ostream& discarded();

    std::filesystem::path path_, partial_;
    std::ofstream out_;
    bool discarding_;
};

// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace grainlab::io
