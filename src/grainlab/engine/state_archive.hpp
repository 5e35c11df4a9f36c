#pragma once
// Binary archives of the engine's state, for samples saved to file and checkpoints: each
// value or array is written as its native bytes, so a state read back is bit for bit the
// one written (same build and platform; the header names both). One visitor lists the
// fields for both directions (Simulation::transfer_state), so writing and reading cannot
// drift apart. On file the archive is a checked record (core/checked_record.hpp): the reader
// gets content whose checksum matched, and still checks every count against the bytes left
// before it allocates.
#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "grainlab/core/errors.hpp"

namespace grainlab::engine {

class StateWriter {
  public:
    static constexpr bool reading = false;
    explicit StateWriter(std::ostream& out) : out_(out) {}

    template <class T>
        requires std::is_trivially_copyable_v<T>
    void operator()(const T& value) {
        out_.write(reinterpret_cast<const char*>(&value), sizeof(T));
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void operator()(const std::vector<T>& values) {
        (*this)(static_cast<std::uint64_t>(values.size()));
        out_.write(reinterpret_cast<const char*>(values.data()),
                   static_cast<std::streamsize>(values.size() * sizeof(T)));
    }
    void operator()(const std::string& text) {
        (*this)(static_cast<std::uint64_t>(text.size()));
        out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    }

  private:
    std::ostream& out_;
};

class StateReader {
  public:
    static constexpr bool reading = true;
    // `source` names the file in messages; `length`: the bytes `in` holds.
    StateReader(std::istream& in, std::string source, std::size_t length)
        : in_(in), source_(std::move(source)), remaining_(length) {}

    template <class T>
        requires std::is_trivially_copyable_v<T>
    void operator()(T& value) {
        read(reinterpret_cast<char*>(&value), sizeof(T));
    }
    // A bool may only hold 0 or 1 (loading any other byte is undefined behaviour): flags are
    // read as bytes and checked.
    void operator()(bool& value) {
        unsigned char byte = 0;
        read(reinterpret_cast<char*>(&byte), 1);
        if (byte > 1) fail("a flag of value " + std::to_string(byte) + " (expected 0 or 1)");
        value = byte == 1;
    }
    template <std::size_t N>
    void operator()(std::array<bool, N>& flags) {
        for (bool& flag : flags) (*this)(flag);
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void operator()(std::vector<T>& values) {
        std::uint64_t n = 0;
        (*this)(n);
        if (n > remaining_ / sizeof(T))
            fail("an array of " + std::to_string(n) + " elements with " +
                 std::to_string(remaining_) + " bytes left");
        values.resize(n);
        read(reinterpret_cast<char*>(values.data()), n * sizeof(T));
    }
    void operator()(std::string& text) {
        std::uint64_t n = 0;
        (*this)(n);
        if (n > (1u << 20) || n > remaining_) fail("a string of implausible size");
        text.resize(n);
        read(text.data(), n);
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(source_ + ": not a state file this build can read: " + what);
    }
    const std::string& source() const { return source_; }
    // Fails unless `count` records of at least `bytes_each` bytes fit in what is left: a
    // count read from the file must be checked before it sizes anything.
    void check_count(std::uint64_t count, std::size_t bytes_each, const std::string& what) const {
        if (count > remaining_ / bytes_each)
            fail(what + " of " + std::to_string(count) + " with " + std::to_string(remaining_) +
                 " bytes left");
    }

  private:
    void read(char* data, std::size_t n) {
        if (n > remaining_) fail("it ends early (truncated?)");
        in_.read(data, static_cast<std::streamsize>(n));
        if (static_cast<std::size_t>(in_.gcount()) != n) fail("it ends early (truncated?)");
        remaining_ -= n;
    }

    std::istream& in_;
    std::string source_;
    std::size_t remaining_;
};

}  // namespace grainlab::engine
