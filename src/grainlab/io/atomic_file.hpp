#pragma once
// An output file that never looks complete unless it is: it is written as NAME.partial and
// renamed to NAME by commit(). If the run fails first, NAME.partial stays behind (useful for
// a post-mortem) and NAME does not exist.
#include <filesystem>
#include <fstream>

namespace grainlab::io {

class AtomicFile {
  public:
    explicit AtomicFile(std::filesystem::path path);  // throws std::runtime_error
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    const std::filesystem::path& path() const { return path_; }

    // Flushes, closes and renames NAME.partial to NAME; throws std::runtime_error on failure.
    void commit();

  private:
    std::filesystem::path path_, partial_;
    std::ofstream out_;
};

// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace grainlab::io
