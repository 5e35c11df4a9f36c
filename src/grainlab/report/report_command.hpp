#pragma once
// The `report` command: figures and an HTML page of one or several run folders, drawn by the
// Python script share/grainlab/report.py (matplotlib) run with the system Python. The script
// owns the contents (docs/report.md); this side finds it and the interpreter and maps the
// outcome to an exit status.
#include <filesystem>
#include <ostream>
#include <vector>

namespace grainlab::report {

// Writes OUTDIR/report.html and OUTDIR/report/*.png; OUTDIR empty means the single folder
// itself. Several folders overlay their stages and fit the critical-state line
// (OUTDIR/critical_state.json). Returns 0, 2 for a missing folder or summary.json (the
// script names the path), 4 when matplotlib is not installed, 1 for anything else.
int report_command(const std::vector<std::filesystem::path>& folders,
                   const std::filesystem::path& outdir, std::ostream& log);

// The report at the end of `grainlab run`: a failure is a warning on `log`, never an error
// of the run, and a system without matplotlib only gets a note.
void report_after_run(const std::filesystem::path& outdir, std::ostream& log);

}  // namespace grainlab::report
