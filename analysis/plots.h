// The report's plots, drawn by gnuplot (Debian's gnuplot-nox). Each plot's data (.dat) and
// script (.gp) are written beside it, so a user can edit and redraw it by hand.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "analysis/summary.h"

namespace dyadsim::analysis {

struct PlotResult {
  std::vector<std::string> images;    // file names relative to the output folder
  std::vector<std::string> captions;  // write_plots: one per image, what it shows in words
  std::string warning;                // non-empty if gnuplot is missing
};

// Writes `text` to `file`; throws std::runtime_error naming the file if it cannot.
void save(const std::filesystem::path& file, const std::string& text);

// Writes DIR/plots/*.dat, *.gp and runs gnuplot to draw *.png and *.svg.
PlotResult write_plots(const Analysis& a, const std::vector<ChoiceRecord>& records,
                       const std::filesystem::path& dir);

// Writes each (name, gnuplot body) as folder/name.gp, with PNG and SVG terminals, and runs
// gnuplot in `folder` (its .dat files are the caller's). Images are named relative to the
// folder's parent. A missing gnuplot is a warning; a failed one, or an empty image, throws
// std::runtime_error naming the script. If gnuplot is interrupted (SIGINT, SIGTERM,
// SIGHUP), this process stops by the same signal.
PlotResult draw_with_gnuplot(const std::filesystem::path& folder,
                             const std::vector<std::pair<std::string, std::string>>& scripts);

}  // namespace dyadsim::analysis
