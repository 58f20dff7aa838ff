#pragma once

// PNGs without a browser, by gnuplot (Debian's gnuplot-nox, pngcairo terminal). Chosen over
// python3-matplotlib because it is one small package with no Python stack behind it (matplotlib
// pulls in python3, numpy and their dependencies, ~100 MB), it takes a plain-text script that C++
// writes directly (no bindings, no intermediate language runtime), and its cairo terminal gives
// antialiased PNGs with UTF-8 labels. The scripts are kept beside the PNGs (plots/*.gp) with their
// data inline, so a figure can be restyled and re-run by hand for a paper.

#include <string>
#include <vector>

#include "report/plot_set.h"

namespace caper::report {

/// `text` as a gnuplot single-quoted string (a quote doubled).
std::string GnuplotString(const std::string& text);

/// The gnuplot commands that write one PNG per plot group of `plots` into `plots_dir`
/// (<group>.png, several plots of a group in a grid), titled with `task`.
std::string PlotsScript(const PlotSet& plots, const std::string& task,
                        const std::string& plots_dir);

/// Runs `gnuplot script...` (found on PATH, or the path given) and waits.
/// Throws std::runtime_error if gnuplot cannot be started ("not found: scripts/install-deps
/// installs gnuplot-nox") or exits with an error (its first error line in the message).
void RunGnuplot(const std::string& gnuplot, const std::vector<std::string>& scripts);

}  // namespace caper::report
