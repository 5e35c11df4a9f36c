#pragma once
// A ParaView data collection (.pvd): datasets with their simulated times. It is rewritten
// (atomically) after each addition, so that it only ever lists files that are complete.
#include <filesystem>
#include <string>
#include <vector>

namespace grainlab::io {

class PvdCollection {
  public:
    explicit PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}

    // Adds `files` (relative to the collection's folder) at `time`, as parts 0, 1, ... of
    // that time step, and rewrites the collection. Throws std::runtime_error on failure.
    void add(double time, const std::vector<std::string>& files);

    const std::filesystem::path& file() const { return file_; }

  private:
    struct DataSet {
        double time;
        std::size_t part;
        std::string file;
    };
    std::filesystem::path file_;
    std::vector<DataSet> datasets_;
};

}  // namespace grainlab::io
