#include "grainlab/core/checked_record.hpp"

#include <array>
#include <cstring>
#include <iterator>

#include "grainlab/core/errors.hpp"

namespace grainlab {
namespace {

constexpr char trailer_tag[8] = {'g', 'l', 'c', 'r', 'c', '3', '2', 'c'};
constexpr std::size_t trailer_size = sizeof trailer_tag + 8 + 4;

// The byte-wise table of the reflected polynomial.
constexpr std::array<std::uint32_t, 256> crc_table() {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
        t[i] = c;
    }
    return t;
}
constexpr std::array<std::uint32_t, 256> table = crc_table();

}  // namespace

std::uint32_t crc32c(std::string_view data, std::uint32_t crc) {
    crc = ~crc;
    for (const char byte : data)
        crc = table[(crc ^ static_cast<unsigned char>(byte)) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

void write_checked_record(std::ostream& out, std::string_view content) {
    const std::uint64_t length = content.size();
    const std::uint32_t crc = crc32c(content);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.write(trailer_tag, sizeof trailer_tag);
    out.write(reinterpret_cast<const char*>(&length), sizeof length);
    out.write(reinterpret_cast<const char*>(&crc), sizeof crc);
}

std::string read_checked_record(std::istream& in, const std::string& source, const std::string& what) {
    std::string all{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    auto damaged = [&](const std::string& why) {
        return InputError(source + ": damaged " + what + ": " + why);
    };
    if (all.size() < trailer_size)
        throw damaged("it is shorter than its trailer (truncated, or not written by grainlab)");
    const char* trailer = all.data() + all.size() - trailer_size;
    if (std::memcmp(trailer, trailer_tag, sizeof trailer_tag) != 0)
        throw damaged("it does not end with its checksum (truncated, or not written by grainlab)");
    std::uint64_t length = 0;
    std::uint32_t crc = 0;
    std::memcpy(&length, trailer + sizeof trailer_tag, sizeof length);
    std::memcpy(&crc, trailer + sizeof trailer_tag + sizeof length, sizeof crc);
    all.resize(all.size() - trailer_size);
    if (length != all.size())
        throw damaged("its trailer gives " + std::to_string(length) + " bytes of content, the file has " +
                      std::to_string(all.size()));
    if (crc32c(all) != crc) throw damaged("checksum mismatch (CRC-32C): a byte of it changed");
    return all;
}

}  // namespace grainlab
