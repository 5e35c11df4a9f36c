#include "grainlab/io/stl_reader.hpp"

#include <fmt/format.h>

#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>

#include "grainlab/core/errors.hpp"

namespace grainlab::io {
namespace {

using boundary::Triangle;

constexpr std::size_t header_bytes = 80;
constexpr std::size_t count_bytes = 4;
constexpr std::size_t record_bytes = 50;  // normal, three vertices (12 float32), attribute (2)

std::uint32_t little_endian_u32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
}

float little_endian_float(const std::string& bytes, std::size_t at) {
    static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559);
    return std::bit_cast<float>(little_endian_u32(bytes, at));
}

std::vector<Triangle> parse_binary(const std::string& bytes, std::uint32_t count) {
    std::vector<Triangle> facets(count);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t record = header_bytes + count_bytes + k * record_bytes;
        auto vertex = [&](int i) {
            const std::size_t at = record + 12 + 12 * static_cast<std::size_t>(i);
            return Vec3(little_endian_float(bytes, at), little_endian_float(bytes, at + 4),
                        little_endian_float(bytes, at + 8));
        };
        facets[k] = {vertex(0), vertex(1), vertex(2)};
    }
    return facets;
}

// Whitespace-separated tokens of an ASCII STL, with the line each starts on.
class Tokens {
  public:
    Tokens(const std::string& path, std::string_view text) : path_(path), text_(text) {}

    bool at_end() {
        skip_space();
        return pos_ == text_.size();
    }
    std::size_t line() const { return line_; }

    std::string_view next(std::string_view expected) {
        skip_space();
        if (pos_ == text_.size())
            fail(fmt::format("expected {}, found the end of the file", expected));
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    void keyword(std::string_view word) {
        const std::string_view found = next(fmt::format("'{}'", word));
        if (!same_word(found, word)) fail(fmt::format("expected '{}', found '{}'", word, found));
    }
    double number(std::string_view what) {
        std::string_view token = next(what);
        std::string_view digits = token;
        if (!digits.empty() && digits.front() == '+')
            digits.remove_prefix(1);  // from_chars rejects '+'
        double v = 0.0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v))
            fail(fmt::format("expected {} (a finite number), found '{}'", what, token));
        return v;
    }
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(fmt::format("{}:{}: malformed ASCII STL: {}", path_, line_, message));
    }

    static bool same_word(std::string_view a, std::string_view b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
        return true;
    }

  private:
    void skip_space() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            if (text_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }

    const std::string& path_;
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

// solid NAME / { facet normal n n n / outer loop / vertex x y z (x3) / endloop / endfacet }
// / endsolid NAME, possibly several solids in one file. Names run to the end of the line.
std::vector<Triangle> parse_ascii(const std::string& path, const std::string& text,
                                  std::vector<std::size_t>& facet_lines) {
    Tokens tokens(path, text);
    std::vector<Triangle> facets;
    do {
        tokens.keyword("solid");
        tokens.skip_line();
        for (;;) {
            const std::string_view word = tokens.next("'facet' or 'endsolid'");
            if (Tokens::same_word(word, "endsolid")) break;
            if (!Tokens::same_word(word, "facet"))
                tokens.fail(fmt::format("expected 'facet' or 'endsolid', found '{}'", word));
            facet_lines.push_back(tokens.line());
            tokens.keyword("normal");
            for (int i = 0; i < 3; ++i) tokens.number("a normal component");
            tokens.keyword("outer");
            tokens.keyword("loop");
            Vec3 corner[3];
            for (Vec3& v : corner) {
                tokens.keyword("vertex");
                v.x = tokens.number("a vertex coordinate");
                v.y = tokens.number("a vertex coordinate");
                v.z = tokens.number("a vertex coordinate");
            }
            tokens.keyword("endloop");
            tokens.keyword("endfacet");
            facets.push_back({corner[0], corner[1], corner[2]});
        }
        tokens.skip_line();
    } while (!tokens.at_end());
    return facets;
}

bool starts_with_solid(const std::string& bytes) {
    std::size_t i = 0;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    return Tokens::same_word(std::string_view(bytes).substr(i, 5), "solid");
}

}  // namespace

std::vector<Triangle> read_stl(const std::string& path, double scale) {
    if (!(std::isfinite(scale) && scale > 0.0))
        throw InputError(fmt::format(
            "{}: the STL scale factor must be a finite positive number, found {}", path, scale));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the STL file", path));
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(fmt::format("{}: cannot read the STL file", path));

    std::vector<Triangle> facets;
    std::vector<std::size_t> facet_lines;  // ASCII only: where each facet starts
    const std::uint64_t size = bytes.size();
    const bool has_header = size >= header_bytes + count_bytes;
    const std::uint32_t count = has_header ? little_endian_u32(bytes, header_bytes) : 0;
    const std::uint64_t binary_size =
        header_bytes + count_bytes + std::uint64_t{count} * record_bytes;
    if (has_header && binary_size == size) {
        facets = parse_binary(bytes, count);
    } else if (starts_with_solid(bytes)) {
        try {
            facets = parse_ascii(path, bytes, facet_lines);
        } catch (const InputError& e) {
            if (!has_header) throw;
            // A binary file whose header starts with "solid" but whose size is wrong reads as
            // bad ASCII; say both readings, since either may be what the user has.
            throw InputError(fmt::format(
                "{} (read as binary instead, its header declares {} facets = {} bytes, but the "
                "file has {} bytes)",
                e.what(), count, binary_size, size));
        }
    } else if (has_header) {
        throw InputError(fmt::format(
            "{}: truncated or corrupt binary STL: the header declares {} facets, which take {} "
            "bytes, but the file has {} bytes",
            path, count, binary_size, size));
    } else {
        throw InputError(fmt::format(
            "{}: not an STL file: expected ASCII text starting with 'solid' or a binary file of "
            "at least {} bytes, found {} bytes",
            path, header_bytes + count_bytes, size));
    }

    if (facets.empty())
        throw InputError(
            fmt::format("{}: the STL file holds zero facets (expected at least one)", path));
    auto where = [&](std::size_t k) {
        return facet_lines.empty() ? fmt::format("facet {}", k)
                                   : fmt::format("facet {} (line {})", k, facet_lines[k]);
    };
    std::vector<std::size_t> degenerate;
    for (std::size_t k = 0; k < facets.size(); ++k) {
        Triangle& t = facets[k];
        t = {t.a * scale, t.b * scale, t.c * scale};
        for (const Vec3& v : {t.a, t.b, t.c})
            if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
                throw InputError(fmt::format("{}: {} (counted from 0) has a non-finite coordinate",
                                             path, where(k)));
        if (boundary::is_degenerate(t)) degenerate.push_back(k);
    }
    if (!degenerate.empty()) {
        std::string list;
        const std::size_t shown = std::min<std::size_t>(degenerate.size(), 10);
        for (std::size_t i = 0; i < shown; ++i) list += (i == 0 ? "" : ", ") + where(degenerate[i]);
        if (shown < degenerate.size())
            list += fmt::format(", ... ({} more)", degenerate.size() - shown);
        throw InputError(fmt::format(
            "{}: {} of {} facets are degenerate (zero area: collinear or repeated corners), "
            "counted from 0: {}",
            path, degenerate.size(), facets.size(), list));
    }
    return facets;
}

}  // namespace grainlab::io
