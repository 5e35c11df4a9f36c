#include "grainlab/io/atomic_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace grainlab::io {

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), partial_(path_.string() + ".partial") {
    out_.open(partial_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error(fmt::format("cannot write {}", partial_.string()));
}

void AtomicFile::commit() {
    out_.flush();
    const bool ok = out_.good();
    out_.close();
    if (!ok) throw std::runtime_error(fmt::format("writing {} failed", partial_.string()));
    std::error_code ec;
    std::filesystem::rename(partial_, path_, ec);
    if (ec)
        throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", partial_.string(),
                                             path_.string(), ec.message()));
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    AtomicFile f(path);
    f.stream() << text;
    f.commit();
}

}  // namespace grainlab::io
