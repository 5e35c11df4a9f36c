#pragma once
// Reading a stage's time series (<stage>.csv, docs/output.md) or a particle file back in the
// tests: a table of named numeric columns, one row per observed step or particle.
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainlab::testing {

class SeriesCsv {
  public:
    // Throws std::runtime_error for a missing file or a row whose width differs from the
    // header's.
    explicit SeriesCsv(const std::filesystem::path& file) {
        std::ifstream in(file);
        if (!in) throw std::runtime_error(file.string() + ": cannot open");
        std::string line;
        std::getline(in, line);
        std::stringstream header(line);
        for (std::string name; std::getline(header, name, ',');) {
            index_[name] = names_.size();
            names_.push_back(name);
        }
        while (std::getline(in, line)) {
            std::vector<double> values;
            std::stringstream cells(line);
            for (std::string cell; std::getline(cells, cell, ',');)
                values.push_back(number(cell));
            if (values.size() != names_.size())
                throw std::runtime_error(file.string() + ": row " + std::to_string(rows_.size()) +
                                         " has " + std::to_string(values.size()) +
                                         " values, the header " + std::to_string(names_.size()));
            rows_.push_back(std::move(values));
        }
    }

    std::size_t rows() const { return rows_.size(); }
    bool has(const std::string& column) const { return index_.count(column) != 0; }

    // The value of `column` in row `row` (std::out_of_range for an unknown column).
    double at(std::size_t row, const std::string& column) const {
        return rows_.at(row).at(index_.at(column));
    }
    double front(const std::string& column) const { return at(0, column); }
    double back(const std::string& column) const { return at(rows_.size() - 1, column); }

    double max(const std::string& column) const {
        const auto values = this->column(column);
        return *std::max_element(values.begin(), values.end());
    }

    // The whole column, and the column less its first row's value (a change over the stage).
    std::vector<double> column(const std::string& name) const {
        const std::size_t k = index_.at(name);
        std::vector<double> values;
        for (const auto& row : rows_) values.push_back(row[k]);
        return values;
    }
    std::vector<double> change(const std::string& name) const {
        std::vector<double> values = column(name);
        const double first = values.front();
        for (double& v : values) v -= first;
        return values;
    }

    // The stage's balance error over its boundary work, from the cumulative ledger columns.
    double stage_energy_error_rel() const {
        return (back("energy_error") - front("energy_error")) /
               (back("W_boundary") - front("W_boundary"));
    }

  private:
    // A text cell (the material column of a particle file) reads as NaN.
    static double number(const std::string& cell) {
        try {
            return std::stod(cell);
        } catch (const std::invalid_argument&) {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    std::vector<std::string> names_;
    std::map<std::string, std::size_t> index_;
    std::vector<std::vector<double>> rows_;
};

}  // namespace grainlab::testing
