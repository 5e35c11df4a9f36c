#include "grainlab/io/particle_csv.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"

namespace grainlab::io {
namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) {
        const auto b = cell.find_first_not_of(" \t\r");
        const auto e = cell.find_last_not_of(" \t\r");
        cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
    }
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

}  // namespace

std::vector<ParticleRecord> read_particle_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the particle file", path));
    std::string line;
    if (!std::getline(in, line))
        throw InputError(fmt::format("{}: expected a header row 'x,y,z,r,...', found an empty file", path));
    // A UTF-8 byte-order mark, as spreadsheet programs write it, is not part of the header.
    if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::vector<std::string> header = split(line);
    std::map<std::string, std::size_t> column;
    static const char* known[] = {"x",  "y",  "z",  "r",        "vx", "vy", "vz",
                                  "wx", "wy", "wz", "material", "b",  "angle"};
    for (std::size_t c = 0; c < header.size(); ++c) {
        bool ok = false;
        for (const char* k : known) ok = ok || header[c] == k;
        if (!ok)
            throw InputError(fmt::format(
                "{}:1: unknown column '{}'; expected x,y,z,r and optionally vx,vy,vz,wx,wy,wz,"
                "material,b,angle",
                path, header[c]));
        if (!column.emplace(header[c], c).second)
            throw InputError(fmt::format("{}:1: column {} repeats '{}' (column {}); each column once",
                                         path, c + 1, header[c], column[header[c]] + 1));
    }
    for (const char* required : {"x", "y", "z", "r"})
        if (!column.count(required))
            throw InputError(fmt::format("{}:1: missing required column '{}' (header is '{}')",
                                         path, required, line));
    if (column.count("angle") && !column.count("b"))
        throw InputError(fmt::format("{}:1: column 'angle' turns an ellipse: it needs the "
                                     "column 'b' (the other semi-axis) too",
                                     path));

    std::vector<ParticleRecord> records;
    std::size_t line_number = 1;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::vector<std::string> cells = split(line);
        if (cells.size() != header.size())
            throw InputError(fmt::format("{}:{}: expected {} values, found {}", path, line_number,
                                         header.size(), cells.size()));
        auto number = [&](const char* name, double fallback) {
            auto it = column.find(name);
            if (it == column.end()) return fallback;
            const std::string& text = cells[it->second];
            std::size_t used = 0;
            double v = 0.0;
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != text.size() || !std::isfinite(v))
                throw InputError(fmt::format("{}:{}: column '{}' expects a finite number, found '{}'",
                                             path, line_number, name, text));
            return v;
        };
        ParticleRecord r;
        r.line = line_number;
        r.position = {number("x", 0), number("y", 0), number("z", 0)};
        r.radius = number("r", 0);
        if (!(r.radius > 0.0))
            throw InputError(fmt::format("{}:{}: radius must be positive, found {}", path,
                                         line_number, cells[column["r"]]));
        if (column.count("b")) {
            r.semi_minor = number("b", 0);
            r.orientation = number("angle", 0);
            if (!(r.semi_minor > 0.0))
                throw InputError(fmt::format("{}:{}: an ellipse's semi-axis b must be positive, "
                                             "found {}",
                                             path, line_number, cells[column["b"]]));
            // r is the semi-major axis: the other one is turned a quarter turn from it.
            if (r.semi_minor > r.radius) {
                std::swap(r.radius, r.semi_minor);
                r.orientation += 0.5 * std::numbers::pi;
            }
        }
        r.velocity = {number("vx", 0), number("vy", 0), number("vz", 0)};
        r.angular_velocity = {number("wx", 0), number("wy", 0), number("wz", 0)};
        if (auto it = column.find("material"); it != column.end()) r.material = cells[it->second];
        records.push_back(r);
    }
    if (records.empty())
        throw InputError(fmt::format("{}: expected at least one particle, found none", path));
    return records;
}

}  // namespace grainlab::io
