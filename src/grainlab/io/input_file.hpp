#pragma once
// Whether a path a scenario names can be read as a file, asked before it is opened, so that
// a folder, a symbolic-link loop or a missing file is an input error naming the key rather
// than a library's words ("basic_filebuf::underflow", "filesystem error: status").
#include <filesystem>
#include <optional>
#include <string>

namespace grainlab::io {

// Empty when `path` is a regular file (after links); else why not: "no file at P",
// "P is a folder, not a file", "P: Too many levels of symbolic links".
std::optional<std::string> why_not_a_file(const std::filesystem::path& path);

}  // namespace grainlab::io
