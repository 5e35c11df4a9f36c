#include "grainlab/io/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "grainlab/core/errors.hpp"

namespace grainlab::io {

namespace {
bool discard_outputs = false;

// Takes every character and keeps none.
class DiscardingBuffer : public std::streambuf {
  protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};
}  // namespace

void AtomicFile::discard_all() { discard_outputs = true; }

std::ostream& AtomicFile::discarded() {
    static DiscardingBuffer buffer;
    static std::ostream stream(&buffer);
    return stream;
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), partial_(path_.string() + ".partial"), discarding_(discard_outputs) {
    if (discarding_) return;
    errno = 0;
    out_.open(partial_, std::ios::binary | std::ios::trunc);
    if (!out_) fail("cannot create", errno);
}

// The stream keeps no error code: errno is that of the failed write, read at once.
void AtomicFile::fail(const char* what, int error_number) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw OutputError(fmt::format("{} {}: {}", what, partial_.string(),
                                  error_number != 0 ? std::strerror(error_number)
                                                    : "the system gave no reason"));
}

void AtomicFile::check() {
    if (discarding_) return;
    if (!out_) fail("writing", errno);
}

void AtomicFile::commit() {
    if (discarding_) return;
    out_.flush();
    if (!out_) fail("writing", errno);
    out_.close();
    if (!out_) fail("closing", errno);
    std::error_code ec;
    std::filesystem::rename(partial_, path_, ec);
    if (ec)
        throw OutputError(fmt::format("cannot rename {} to {}: {}", partial_.string(),
                                      path_.string(), ec.message()));
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    AtomicFile f(path);
    f.stream() << text;
    f.commit();
}

}  // namespace grainlab::io
