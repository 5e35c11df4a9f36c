#pragma once
// Files that protect themselves (saved states, the progress of an interrupted test): the
// content followed by a trailer of 20 bytes, the tag "glcrc32c", the content's length
// (uint64) and its CRC-32C (uint32, Castagnoli polynomial 0x1EDC6F41 reflected as 0x82F63B78,
// initial value and final xor 0xFFFFFFFF; check value 0xE3069283 for "123456789", as in
// RFC 3720, section 12.1). A record whose trailer is missing, whose length disagrees with
// the file's, or whose checksum does not match is refused before any of it is parsed, so a
// flipped byte or a truncated file can never be read as sizes or counts.
#include <cstdint>
#include <istream>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace grainlab {

// CRC-32C of `data`, continuing `crc` (the CRC of what came before; 0 to start).
std::uint32_t crc32c(std::string_view data, std::uint32_t crc = 0);

// Writes `content` and its trailer.
void write_checked_record(std::ostream& out, std::string_view content);

// Reads the whole of `in` and returns its content once the trailer checks out. Throws
// InputError "<source>: damaged <what>: ..." (truncated, not a checked record, checksum
// mismatch) otherwise.
std::string read_checked_record(std::istream& in, const std::string& source, const std::string& what);

// An input stream over a string the caller keeps alive (no copy of a large record).
class StringViewStreambuf : public std::streambuf {
  public:
    explicit StringViewStreambuf(std::string& text) {
        setg(text.data(), text.data(), text.data() + text.size());
    }
};

// A checked record's content (read_checked_record) and a stream over it, for the readers of
// saved states and progress records.
class CheckedRecordInput {
  public:
    CheckedRecordInput(std::istream& in, const std::string& source, const std::string& what)
        : content_(read_checked_record(in, source, what)), buffer_(content_), stream_(&buffer_) {}
    std::istream& stream() { return stream_; }
    std::size_t size() const { return content_.size(); }

  private:
    std::string content_;
    StringViewStreambuf buffer_;
    std::istream stream_;
};

}  // namespace grainlab
