#pragma once

#include <string>
#include <vector>

#include "report/plot_set.h"
#include "report/replay_frames.h"
#include "report/run_data.h"
#include "report/run_verdict.h"

namespace caper::report {

/// The self-contained report.html of a run: the summary (verdict banner, plan, simulation, peaks
/// against limits) as static HTML, so it reads even with scripting off; the replay frames and plot
/// series as an inline JSON block; the bundled script (three.js, uPlot and report/web/src) and
/// styles inline. Nothing is fetched when it opens (the page's Content-Security-Policy forbids it).
/// `frames` may be null (no state.csv). `png_files` are listed under the plots, relative to the
/// run directory; `snapshot_png` (the bytes of plots/snapshots.png, may be empty) is embedded as a
/// data URI under the summary.
std::string RenderHtmlPage(const RunData& run, const PlotSet& plots, const ReplayFrames* frames,
                           const RunPeaks& peaks, const RunVerdict& verdict,
                           const std::vector<std::string>& png_files,
                           const std::string& snapshot_png = "");

/// `bytes` in base64 (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

/// `text` with &, <, >, " escaped.
std::string EscapeHtml(const std::string& text);

}  // namespace caper::report
