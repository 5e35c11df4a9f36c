#include "grainlab/io/input_file.hpp"

#include <fmt/format.h>

namespace grainlab::io {

std::optional<std::string> why_not_a_file(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec && status.type() != std::filesystem::file_type::not_found)
        return fmt::format("{}: {}", path.string(), ec.message());
    switch (status.type()) {
        case std::filesystem::file_type::regular: return std::nullopt;
        case std::filesystem::file_type::not_found: return fmt::format("no file at {}", path.string());
        case std::filesystem::file_type::directory:
            return fmt::format("{} is a folder, not a file", path.string());
        default: return fmt::format("{} is not a regular file", path.string());
    }
}

}  // namespace grainlab::io
