// Records that protect themselves (core/checked_record.hpp): CRC-32C against its published
// check value (RFC 3720: 0xE3069283 for "123456789"), a record read back as written, and
// every kind of damage refused before anything is parsed: a flipped bit anywhere (content
// or trailer), a truncation at any length, bytes appended; the progress record of an
// interrupted test (lab/stage_progress.hpp) likewise.
#include "grainlab/core/checked_record.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "grainlab/core/errors.hpp"
#include "grainlab/lab/stage_progress.hpp"

namespace grainlab {
namespace {

std::string framed(const std::string& content) {
    std::ostringstream out;
    write_checked_record(out, content);
    return out.str();
}

std::string read_back(const std::string& bytes) {
    std::istringstream in(bytes);
    return read_checked_record(in, "f", "record");
}

TEST(CheckedRecord, Crc32cCheckValue) {
    EXPECT_EQ(crc32c("123456789"), 0xE3069283u);
    EXPECT_EQ(crc32c(""), 0u);
    // Continued in two parts, the same as at once.
    EXPECT_EQ(crc32c("56789", crc32c("1234")), 0xE3069283u);
}

TEST(CheckedRecord, ReadsBackWhatWasWritten) {
    std::string content;
    for (int i = 0; i < 1000; ++i) content += static_cast<char>(i * 37);
    EXPECT_EQ(read_back(framed(content)), content);
    EXPECT_EQ(read_back(framed("")), "");
}

TEST(CheckedRecord, EveryFlippedBitAndEveryTruncationIsRefused) {
    const std::string content = "a state of a few dozen bytes, counts and sizes included";
    const std::string bytes = framed(content);
    for (std::size_t at = 0; at < bytes.size(); ++at)
        for (int bit = 0; bit < 8; ++bit) {
            std::string damaged = bytes;
            damaged[at] = static_cast<char>(damaged[at] ^ (1 << bit));
            EXPECT_THROW(read_back(damaged), InputError) << "byte " << at << " bit " << bit;
        }
    for (std::size_t length = 0; length < bytes.size(); ++length)
        EXPECT_THROW(read_back(bytes.substr(0, length)), InputError) << "length " << length;
    EXPECT_THROW(read_back(bytes + "x"), InputError);
    try {
        std::string damaged = bytes;
        damaged[3] ^= 1;
        read_back(damaged);
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "f: damaged record: checksum mismatch (CRC-32C): a byte of it changed");
    }
}

TEST(CheckedRecord, ADamagedProgressRecordIsRefused) {
    lab::StageProgress progress;
    progress.steps_done = 1234;
    progress.rows.resize(3);
    progress.rows[2].step = 99;
    std::ostringstream out;
    lab::write_stage_progress(out, progress);
    const std::string bytes = out.str();
    std::istringstream good(bytes);
    const lab::StageProgress back = lab::read_stage_progress(good, "p");
    EXPECT_EQ(back.steps_done, 1234);
    ASSERT_EQ(back.rows.size(), 3u);
    EXPECT_EQ(back.rows[2].step, 99);
    for (std::size_t at = 0; at < bytes.size(); at += 7) {
        std::string damaged = bytes;
        damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
        std::istringstream in(damaged);
        EXPECT_THROW(lab::read_stage_progress(in, "p"), InputError) << "byte " << at;
    }
}

}  // namespace
}  // namespace grainlab
