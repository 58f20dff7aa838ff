#include "report/report.h"

#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "framework/common/atomic_file.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "report/gnuplot_writer.h"
#include "report/html_page.h"
#include "report/plot_set.h"
#include "report/replay_frames.h"
#include "report/report_input_error.h"
#include "report/run_data.h"
#include "report/snapshot_strip.h"

namespace caper::report {
namespace fs = std::filesystem;

namespace {

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

ReportResult WriteReport(const std::string& run_dir, const ReportOptions& options) {
  RunData loaded;
  try {
    loaded = LoadRun(run_dir);
  } catch (const ReportInputError&) {
    // A page from before would look like this run's report: it goes with the failure.
    std::error_code ignored;
    if (options.html) fs::remove(fs::path(run_dir) / "report.html", ignored);
    throw;
  }
  const RunData& run = loaded;
  const PlotSet plots = BuildPlotSet(run);
  const RunPeaks peaks = ComputePeaks(run);
  ReportResult result;
  result.verdict = JudgeRun(run, peaks);

  std::unique_ptr<ReplayFrames> frames;
  if (run.Motion() && run.Motion()->rows() > 0) {
    const multibody::Model model =
        multibody::ModelFromUrdfFile(options.urdf.empty() ? a1::A1UrdfPath() : options.urdf);
    frames =
        std::make_unique<ReplayFrames>(ComputeReplayFrames(model, run, options.replay_rate_hz));
  }

  // Absolute, so that plots/*.gp can be re-run by hand from any folder.
  const fs::path plots_dir = fs::absolute(fs::path(run_dir) / "plots");
  std::vector<std::string> png_names;
  if (options.png) {
    for (const std::string& group : plots.Groups()) png_names.push_back("plots/" + group + ".png");
    if (frames) png_names.push_back("plots/snapshots.png");
  }
  // PNGs first, so that the page can show the snapshot strip; a gnuplot failure still leaves the
  // page (without the strip), and is thrown after it is written.
  std::exception_ptr png_error;
  std::string strip_png;
  if (options.png && !png_names.empty()) {
    try {
      fs::create_directories(plots_dir);
      std::vector<std::string> scripts;
      if (!plots.empty()) {
        scripts.push_back((plots_dir / "plots.gp").string());
        WriteFileAtomically(scripts.back(), PlotsScript(plots, run.task, plots_dir.string()));
      }
      if (frames) {
        SnapshotStripOptions strip;
        strip.count = options.snapshots;
        scripts.push_back((plots_dir / "snapshots.gp").string());
        WriteFileAtomically(
            scripts.back(),
            SnapshotStripScript(*frames, run, (plots_dir / "snapshots.png").string(), strip));
      }
      RunGnuplot(options.gnuplot, scripts);
      for (const std::string& name : png_names) {
        result.png_paths.push_back((fs::path(run_dir) / name).string());
      }
      if (frames) strip_png = ReadFile(plots_dir / "snapshots.png");
    } catch (const std::exception&) {
      png_error = std::current_exception();
      png_names.clear();
    }
  }
  if (options.html) {
    const fs::path html = fs::path(run_dir) / "report.html";
    try {
      // The whole page or none of it: a full disk never leaves half a page.
      WriteFileAtomically(html.string(), RenderHtmlPage(run, plots, frames.get(), peaks,
                                                        result.verdict, png_names, strip_png));
    } catch (const std::exception&) {
      std::error_code ignored;
      fs::remove(html, ignored);  // not the page of an earlier run of this folder either
      throw;
    }
    result.html_path = html.string();
  }
  if (png_error) std::rethrow_exception(png_error);
  return result;
}

}  // namespace caper::report
