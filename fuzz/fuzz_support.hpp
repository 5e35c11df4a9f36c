#pragma once
// What the fuzz targets share: the readers take a path, so each input is written to a file
// in a folder of the process's own (under TMPDIR, removed at exit), and the outcome is
// judged the same way for every reader. An InputError is the documented refusal of bad
// input; any other exception escaping a reader is a finding, and so is a crash, a sanitizer
// report, a hang (-timeout) or a huge allocation (-rss_limit_mb / -malloc_limit_mb).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>

#include "grainlab/core/errors.hpp"

namespace grainlab::fuzz {

// The process's own folder (mkdtemp), made on first use.
inline const std::filesystem::path& scratch_folder() {
    static const std::filesystem::path folder = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/grainlab-fuzz-XXXXXX";
        if (!mkdtemp(pattern.data())) {
            std::perror("grainlab fuzz: mkdtemp");
            std::abort();
        }
        std::filesystem::path made(pattern);
        static struct Remover {
            std::filesystem::path path;
            ~Remover() {
                std::error_code ignored;
                std::filesystem::remove_all(path, ignored);
            }
        } remover{made};
        return made;
    }();
    return folder;
}

// Writes `bytes` to `name` in the scratch folder and returns its path.
inline std::filesystem::path write_input(std::string_view name, std::string_view bytes) {
    const std::filesystem::path path = scratch_folder() / std::string(name);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
        std::perror("grainlab fuzz: cannot write the input file");
        std::abort();
    }
    return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// GRAINLAB_FUZZ_VERBOSE=1: each reader's outcome on stderr (to see how far an input gets).
inline bool verbose() {
    static const bool on = [] {
        const char* v = std::getenv("GRAINLAB_FUZZ_VERBOSE");
        return v && *v && std::string_view(v) != "0";
    }();
    return on;
}

// Runs `read`; an InputError is an expected outcome, but its message must name the file it
// is about (`names`: any one of them), as every reader's messages do. Anything else escaping
// is reported and aborts, which libFuzzer records as a crash with the input that caused it.
template <class Read>
void expect_input_error_at_most(std::string_view reader,
                                std::initializer_list<std::string_view> names, Read&& read) {
    try {
        read();
        if (verbose()) std::fprintf(stderr, "%.*s: read\n", int(reader.size()), reader.data());
    } catch (const InputError& e) {
        const std::string_view message = e.what();
        if (verbose())
            std::fprintf(stderr, "%.*s: %s\n", int(reader.size()), reader.data(), e.what());
        bool named = false;
        for (std::string_view name : names) named = named || message.find(name) != message.npos;
        if (!named) {
            std::fprintf(stderr, "grainlab fuzz: %.*s: an InputError that names no file: %s\n",
                         int(reader.size()), reader.data(), e.what());
            std::abort();
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "grainlab fuzz: %.*s: an exception other than InputError: %s\n",
                     int(reader.size()), reader.data(), e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "grainlab fuzz: %.*s: a non-standard exception\n", int(reader.size()),
                     reader.data());
        std::abort();
    }
}

}  // namespace grainlab::fuzz
