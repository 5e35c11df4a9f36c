#pragma once
// A campaign file: a base scenario, its factors and the design over them.
//
//   [campaign]
//   scenario = "paper000_cube.toml"   # relative to this file
//   design = "taguchi"                # taguchi | full_factorial | latin_hypercube | table
//   array = "L9"                      # taguchi: optional (default: the smallest that fits)
//   rows = [[1, 1, 1, 1], ...]        # table: 1-based level numbers, one per factor
//   samples = 20                      # latin_hypercube: the number of variants
//   seed = 1                          # latin_hypercube
//   threads = 1                       # --threads of each run
//
//   [[factors]]
//   name = "sigma3"                   # its column in results.csv
//   key = "stages[1].loading.confining"
//   levels = ["100 kPa", "400 kPa", "800 kPa"]
//   # a level may set several keys: levels = [{ "a.b" = 1, "c.d" = "2 mm" }, ...]
//   # latin_hypercube: range = ["1e5 N/m", "1e7 N/m"], scale = "log" (or "linear")
//
//   [analysis]
//   responses = ["shear.results.phi_peak_deg"]   # columns of results.csv (default below)
//   signal_to_noise = "larger"        # larger | smaller | nominal (the best)
//
//   [slurm]                           # --scheduler slurm: what each array task asks for
//   partition = "compute"             # all optional; --cpus-per-task is `threads`
//   time = "2:00:00"
//   memory = "4G"
//   options = ["--account=geo"]       # further sbatch options
#include <filesystem>
#include <string>
#include <vector>

#include "grainlab/campaign/design.hpp"
#include "grainlab/campaign/slurm_array.hpp"

namespace grainlab::campaign {

struct CampaignFile {
    std::filesystem::path file;
    std::filesystem::path scenario;  // resolved against the campaign file's folder
    Design design;
    std::vector<Factor> factors;
    int threads = 1;
    std::vector<std::string> responses;  // empty: the defaults (campaign/main_effects.hpp)
    std::string signal_to_noise = "larger";
    SlurmResources slurm;
};

// Throws InputError naming the file, the key path, what was expected and what was found.
CampaignFile read_campaign(const std::filesystem::path& file);

}  // namespace grainlab::campaign
