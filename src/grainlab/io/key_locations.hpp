#pragma once
// Where each key of a scenario was written, for the errors found after the scenario is read
// (the time step against the stability estimate, a gas that does not fit, a saved state's
// step): they name FILE:LINE like the reader's own. Key paths as in messages and --set:
// "simulation.time_step", "stages[1].loading.confining".
#include <toml++/toml.h>

#include <map>
#include <string>
#include <string_view>

namespace grainlab::io {

class KeyLocations {
  public:
    KeyLocations() = default;
    KeyLocations(const toml::table& document, std::string file);

    // "FILE:LINE" of `key_path`, or of the nearest enclosing key written; "FILE" when none.
    std::string where(std::string_view key_path) const;

  private:
    void visit(const toml::node& node, const std::string& path);

    std::string file_;
    std::map<std::string, unsigned, std::less<>> lines_;
};

}  // namespace grainlab::io
