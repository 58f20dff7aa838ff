#include "report/gnuplot_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace caper::report {
namespace fs = std::filesystem;

std::string GnuplotString(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\n') continue;
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::string PlotsScript(const PlotSet& plots, const std::string& task,
                        const std::string& plots_dir) {
  std::ostringstream gp;
  gp.precision(6);
  gp << "# The report's plots (report/gnuplot_writer.cc); data inline, run with gnuplot.\n"
     << "set encoding utf8\n"
     << "set datafile missing 'NaN'\n"
     << "set grid lc rgb '#dddddd'\n"
     << "set key outside right top vertical samplen 2 spacing 1.0 font ',9'\n";
  for (const std::string& group : plots.Groups()) {
    std::vector<const Plot*> members;
    for (const Plot& p : plots.plots) {
      if (p.group == group) members.push_back(&p);
    }
    // One datablock per group: time, then every series its plots draw.
    std::vector<std::string> keys;
    for (const Plot* p : members) {
      for (const PlotLine& line : p->lines) {
        if (plots.series.count(line.key) &&
            std::find(keys.begin(), keys.end(), line.key) == keys.end()) {
          keys.push_back(line.key);
        }
      }
    }
    gp << "$" << group << " << EOD\n";
    for (std::size_t r = 0; r < plots.time.size(); ++r) {
      gp << plots.time[r];
      for (const std::string& key : keys) {
        const double v = plots.series.at(key)[r];
        gp << ' ';
        if (std::isfinite(v)) {
          gp << v;
        } else {
          gp << "NaN";
        }
      }
      gp << '\n';
    }
    gp << "EOD\n";
    const int n = static_cast<int>(members.size());
    const int cols = n == 1 ? 1 : 2;
    const int rows = n == 2 ? 2 : (n + cols - 1) / cols;
    const int width = cols == 1 ? 1200 : 1800;
    const int height = n == 2 ? 900 : 100 + 420 * rows;
    gp << "set terminal pngcairo size " << width << "," << height
       << " noenhanced font 'Sans,10' background '#ffffff'\n"
       << "set output " << GnuplotString((fs::path(plots_dir) / (group + ".png")).string()) << "\n";
    if (n == 2) {
      gp << "set multiplot layout 2,1 title " << GnuplotString(task + ": " + group)
         << " font ',13'\n";
    } else {
      gp << "set multiplot layout " << rows << "," << cols << " title "
         << GnuplotString(task + ": " + group) << " font ',13'\n";
    }
    for (const Plot* p : members) {
      gp << "set title " << GnuplotString(p->title) << "\n"
         << "set xlabel 'time (s)'\nset ylabel " << GnuplotString(p->ylabel) << "\n";
      if (p->fixed_y) {
        gp << "set yrange [" << p->y_min << ":" << p->y_max << "]\n";
      } else {
        gp << "set autoscale y\n";
      }
      gp << "plot ";
      bool first = true;
      for (const PlotLine& line : p->lines) {
        const auto it = std::find(keys.begin(), keys.end(), line.key);
        if (it == keys.end()) continue;
        const int column = static_cast<int>(it - keys.begin()) + 2;
        const int dash = line.dash == "dashed" ? 2 : line.dash == "dotted" ? 3 : 1;
        gp << (first ? "" : ", \\\n     ") << "$" << group << " using 1:" << column << " with "
           << (line.step ? "steps" : "lines") << " lc rgb '" << line.color << "' dt " << dash
           << " lw " << (dash == 1 ? 1.5 : 1.2) << " title " << GnuplotString(line.label);
        first = false;
      }
      for (const PlotLimit& limit : p->limits) {
        gp << (first ? "" : ", \\\n     ") << limit.value
           << " with lines lc rgb '#cc0000' dt 4 lw 1.2 title " << GnuplotString(limit.label);
        first = false;
      }
      if (first) gp << "NaN notitle";
      gp << "\n";
    }
    gp << "unset multiplot\nset output\n";
  }
  return gp.str();
}

void RunGnuplot(const std::string& gnuplot, const std::vector<std::string>& scripts) {
  if (scripts.empty()) return;
  // gnuplot's stderr goes to a file beside the first script, read back for the error message.
  const std::string log = scripts.front() + ".log";
  std::vector<std::string> args{gnuplot};
  args.insert(args.end(), scripts.begin(), scripts.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw std::runtime_error("cannot run " + gnuplot + ": " + std::strerror(spawned) +
                             " (scripts/install-deps installs gnuplot-nox)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream in(log);
  std::string line, first_error;
  while (std::getline(in, line)) {
    if (first_error.empty() && line.find_first_not_of(" \t^") != std::string::npos &&
        line.find("arning") == std::string::npos) {
      first_error = line;
    }
  }
  in.close();
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      throw std::runtime_error("cannot run " + gnuplot +
                               " (not found: scripts/install-deps installs gnuplot-nox)");
    }
    throw std::runtime_error(gnuplot + " failed on " + scripts.front() + ": " + first_error);
  }
  fs::remove(log);
}

}  // namespace caper::report
