#include "report/robust_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "framework/common/atomic_file.h"
#include "report/html_page.h"

namespace caper::report {
namespace {

constexpr double kWidth = 360, kHeight = 220, kLeft = 48, kBottom = 36, kTop = 12, kRight = 12;
constexpr const char* kSuccess = "#2e7d32";
constexpr const char* kFailure = "#c62828";

std::string Number(double x, int digits = 3) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, x);
  return buffer;
}

struct Axes {
  double x0, x1, y0, y1;
  double X(double x) const {
    return kLeft + (x1 > x0 ? (x - x0) / (x1 - x0) : 0.5) * (kWidth - kLeft - kRight);
  }
  double Y(double y) const {
    return kHeight - kBottom - (y1 > y0 ? (y - y0) / (y1 - y0) : 0.5) * (kHeight - kBottom - kTop);
  }
};

// An SVG chart's frame: axes, ticks at the ends, labels.
std::string Frame(const Axes& a, const std::string& x_label, const std::string& y_label) {
  std::string s = "<svg viewBox=\"0 0 " + Number(kWidth) + " " + Number(kHeight) + "\" width=\"" +
                  Number(kWidth) + "\" height=\"" + Number(kHeight) + "\">";
  s += "<rect x=\"" + Number(kLeft) + "\" y=\"" + Number(kTop) + "\" width=\"" +
       Number(kWidth - kLeft - kRight) + "\" height=\"" + Number(kHeight - kTop - kBottom) +
       "\" fill=\"none\" stroke=\"#999\"/>";
  const auto text = [&](double x, double y, const std::string& t, const char* anchor) {
    s += "<text x=\"" + Number(x, 5) + "\" y=\"" + Number(y, 5) +
         "\" font-size=\"10\" "
         "text-anchor=\"" +
         anchor + "\">" + EscapeHtml(t) + "</text>";
  };
  text(kLeft, kHeight - kBottom + 12, Number(a.x0), "start");
  text(kWidth - kRight, kHeight - kBottom + 12, Number(a.x1), "end");
  text(kLeft - 4, kHeight - kBottom, Number(a.y0), "end");
  text(kLeft - 4, kTop + 8, Number(a.y1), "end");
  text((kLeft + kWidth - kRight) / 2, kHeight - 6, x_label, "middle");
  s += "<text x=\"12\" y=\"" + Number((kTop + kHeight - kBottom) / 2, 5) +
       "\" font-size=\"10\" text-anchor=\"middle\" transform=\"rotate(-90 12 " +
       Number((kTop + kHeight - kBottom) / 2, 5) + ")\">" + EscapeHtml(y_label) + "</text>";
  return s;
}

std::string Histogram(const RobustPage& p) {
  const int bins = 20;
  double top = p.max_position_error * 1.5;
  for (const double e : p.position_error) top = std::max(top, e);
  std::vector<int> ok(bins, 0), bad(bins, 0);
  for (int i = 0; i < p.trials; ++i) {
    const int b = std::clamp(static_cast<int>(p.position_error[i] / top * bins), 0, bins - 1);
    (p.success[i] ? ok : bad)[b]++;
  }
  int most = 1;
  for (int b = 0; b < bins; ++b) most = std::max(most, ok[b] + bad[b]);
  const Axes a{0.0, top, 0.0, static_cast<double>(most)};
  std::string s = Frame(a, "COM error 1 s after touchdown (m)", "trials");
  for (int b = 0; b < bins; ++b) {
    const double x0 = a.X(top * b / bins), x1 = a.X(top * (b + 1) / bins);
    const auto bar = [&](int from, int count, const char* color) {
      if (count == 0) return;
      s += "<rect x=\"" + Number(x0, 5) + "\" y=\"" + Number(a.Y(from + count), 5) + "\" width=\"" +
           Number(x1 - x0 - 1, 5) + "\" height=\"" + Number(a.Y(from) - a.Y(from + count), 5) +
           "\" fill=\"" + color + "\"/>";
    };
    bar(0, ok[b], kSuccess);
    bar(ok[b], bad[b], kFailure);
  }
  const double bar_x = a.X(p.max_position_error);
  s += "<line x1=\"" + Number(bar_x, 5) + "\" x2=\"" + Number(bar_x, 5) + "\" y1=\"" +
       Number(kTop) + "\" y2=\"" + Number(kHeight - kBottom) +
       "\" stroke=\"#333\" stroke-dasharray=\"4 3\"/></svg>";
  return s;
}

std::string Scatter(const RobustPage& p, int column) {
  double x0 = 1e300, x1 = -1e300, y1 = p.max_position_error * 1.5;
  for (int i = 0; i < p.trials; ++i) {
    x0 = std::min(x0, p.values[i][column]);
    x1 = std::max(x1, p.values[i][column]);
    y1 = std::max(y1, p.position_error[i]);
  }
  const Axes a{x0, x1, 0.0, y1};
  std::string s = Frame(a, p.columns[column], "COM error (m)");
  for (int i = 0; i < p.trials; ++i) {
    s += "<circle cx=\"" + Number(a.X(p.values[i][column]), 5) + "\" cy=\"" +
         Number(a.Y(p.position_error[i]), 5) + "\" r=\"2.5\" fill=\"" +
         (p.success[i] ? kSuccess : kFailure) + "\"><title>trial " + std::to_string(i) +
         (p.success[i] ? "" : ": " + EscapeHtml(p.failure[i])) + "</title></circle>";
  }
  s += "</svg>";
  return s;
}

}  // namespace

void WriteRobustPage(const std::string& path, const RobustPage& p) {
  const auto n = static_cast<std::size_t>(p.trials);
  if (p.values.size() != n || p.success.size() != n || p.position_error.size() != n ||
      p.failure.size() != n) {
    throw std::invalid_argument("WriteRobustPage: " + path + ": every per-trial list needs " +
                                std::to_string(p.trials) + " entries");
  }
  for (const std::vector<double>& row : p.values) {
    if (row.size() != p.columns.size()) {
      throw std::invalid_argument("WriteRobustPage: " + path +
                                  ": a trial's values are not one per column");
    }
  }
  const double rate = p.trials > 0 ? static_cast<double>(p.successes) / p.trials : 0.0;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "style-src 'unsafe-inline'; frame-src 'self'\">"
      "<title>caper robust: " +
      EscapeHtml(p.task) +
      "</title><style>"
      "body{font-family:sans-serif;margin:1.5em;color:#222}"
      ".grid{display:flex;flex-wrap:wrap;gap:12px}"
      ".grid figure{margin:0}figcaption{font-size:12px;color:#555}"
      "table{border-collapse:collapse}td,th{padding:2px 10px;border-bottom:1px solid #ddd}"
      ".ok{color:" +
      std::string(kSuccess) + "}.bad{color:" + kFailure +
      "}"
      "iframe{width:100%;height:720px;border:1px solid #ccc}</style></head><body>";
  html += "<h1>Robustness of " + EscapeHtml(p.task) + "</h1>";
  html += "<p id=\"rate\" class=\"" + std::string(rate >= 0.9 ? "ok" : "bad") + "\"><b>" +
          std::to_string(p.successes) + " of " + std::to_string(p.trials) + " trials landed (" +
          Number(100 * rate, 3) + " %)</b>, 95 % interval [" + Number(100 * p.ci_low, 3) + " %, " +
          Number(100 * p.ci_high, 3) + " %] (Wilson).</p>";
  html += "<h2>Failures</h2>";
  if (p.failures.empty()) {
    html += "<p>None.</p>";
  } else {
    html += "<table><tr><th>reason</th><th>trials</th></tr>";
    for (const auto& [reason, count] : p.failures) {
      html += "<tr><td>" + EscapeHtml(reason) + "</td><td>" + std::to_string(count) + "</td></tr>";
    }
    html += "</table>";
  }
  html += "<h2>Landing error</h2><div class=\"grid\"><figure>" + Histogram(p) +
          "<figcaption>green: landed, red: failed; dashed: the " + Number(p.max_position_error) +
          " m bar</figcaption></figure></div>";
  html += "<h2>Landing error against each perturbation</h2><div class=\"grid\">";
  for (std::size_t c = 0; c < p.columns.size(); ++c) {
    html += "<figure>" + Scatter(p, static_cast<int>(c)) + "</figure>";
  }
  html += "</div>";
  if (!p.worst_report.empty()) {
    html += "<h2>The worst trial (" + std::to_string(p.worst_trial) + ")</h2><p><a href=\"" +
            EscapeHtml(p.worst_report) + "\">Open its report</a> (replay, plots).</p><iframe src=\"" +
            EscapeHtml(p.worst_report) + "\" title=\"worst trial\"></iframe>";
  }
  html += "</body></html>\n";
  WriteFileAtomically(path, html);
}

}  // namespace caper::report
