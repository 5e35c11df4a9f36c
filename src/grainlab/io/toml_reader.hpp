#pragma once
// Typed, validated reading of one TOML table of a scenario. Every getter records the key it
// was asked for, so finish() can reject the keys nobody asked for, with a "did you mean"
// suggestion. Every failure is an InputError worded
//   FILE:LINE: key.path: expected WHAT, found WHAT
#include <toml++/toml.h>

#include <array>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grainlab/core/vec3.hpp"
#include "grainlab/io/units.hpp"

namespace grainlab::io {

// Admissible range of a number, used for validation and in messages.
struct Bounds {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;

    static Bounds any() { return {}; }
    static Bounds positive() { return {0.0, Bounds{}.hi, true, false}; }
    static Bounds non_negative() { return {0.0, Bounds{}.hi, false, false}; }
    static Bounds open(double lo, double hi) { return {lo, hi, true, true}; }
    static Bounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }
    static Bounds closed_open(double lo, double hi) { return {lo, hi, false, true}; }

    bool contains(double v) const;
    std::string describe() const;  // "> 0", ">= 0", "in (-1, 0.5)"; empty when unbounded
};

class TableReader {
  public:
    // `path` is the key path of the table ("" for the root, "materials[0]", "sample.gas").
    TableReader(const toml::table& table, std::string file, std::string path);

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    std::string path_of(std::string_view key) const;
    // "FILE:LINE" of a node, or of this table when the node is null.
    std::string location(const toml::node* node) const;

    // Declares the keys this table may hold and rejects any other one at once (before any
    // "missing key" message, which a misspelt key would otherwise cause).
    void accept_only(std::initializer_list<std::string_view> keys);

    bool has(std::string_view key);
    const toml::node* node(std::string_view key);

    double quantity(std::string_view key, Dimension d, Bounds b = {});
    std::optional<double> optional_quantity(std::string_view key, Dimension d, Bounds b = {});
    double quantity_or(std::string_view key, Dimension d, double fallback, Bounds b = {});
    Vec3 vector(std::string_view key, Dimension d);
    std::optional<Vec3> optional_vector(std::string_view key, Dimension d);
    std::optional<std::array<bool, 3>> optional_flags(std::string_view key);
    bool boolean_or(std::string_view key, bool fallback);
    std::string string(std::string_view key);
    std::optional<std::string> optional_string(std::string_view key);
    std::optional<long long> optional_integer(
        std::string_view key, long long min, long long max = std::numeric_limits<long long>::max());
    std::optional<TableReader> optional_table(std::string_view key);
    TableReader table(std::string_view key);
    // The tables of an array of tables ([[stages]]); empty when the key is absent.
    std::vector<TableReader> array_of_tables(std::string_view key);

    // Rejects any key of the table that no getter asked for.
    void finish() const;

    [[noreturn]] void fail(std::string_view key, std::string_view expected,
                           std::string_view found) const;
    [[noreturn]] void fail_missing(std::string_view key, std::string_view expected) const;

    // Converts a number node (or a string with a unit) to SI; `key_path` names it in messages.
    double to_quantity(const toml::node& n, const std::string& key_path, Dimension d,
                       Bounds b) const;
    // The `count` quantities of an array node (a point [x, y], a disc [x, y, r]).
    std::vector<double> quantities_at(const toml::node& n, const std::string& key_path,
                                      Dimension d, std::size_t count) const;
    // The elements of an array node (a list of points), failing on any other node.
    const toml::array& array_at(const toml::node& n, const std::string& key_path,
                                std::string_view expected) const;
    [[noreturn]] void fail_node(const toml::node* n, const std::string& key_path,
                                std::string_view expected, std::string_view found) const;

  private:

    const toml::table& table_;
    std::string file_;
    std::string path_;
    std::vector<std::string> known_;
};

// How a node looks in a message: "0.7", "\"2 m\"", "true", "an array of 2 values", "a table".
std::string describe_node(const toml::node& n);

}  // namespace grainlab::io
