#include "report/html_page.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "framework/math/format_fixed.h"
#include "report/report_assets.h"

namespace caper::report {
namespace {

using math::FormatFixed;

using nlohmann::json;

// Keeps the JSON small: positions to 0.01 mm, angles to 1e-4 rad, forces to 0.1 mN.
double Round(double v, double quantum = 1e-4) {
  return std::isfinite(v) ? std::round(v / quantum) * quantum : v;
}

const json* Find(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

std::string Value(const json* j, int digits = 3) {
  if (!j || j->is_null()) return "—";
  if (j->is_number_float()) return FormatFixed(j->get<double>(), digits);
  if (j->is_string()) return j->get<std::string>();
  if (j->is_boolean()) return j->get<bool>() ? "yes" : "no";
  return j->dump();
}

void Row(std::ostringstream& html, const std::string& label, const std::string& value,
         const std::string& css = "") {
  html << "<tr><th>" << EscapeHtml(label) << "</th><td"
       << (css.empty() ? "" : " class=\"" + css + "\"") << ">" << EscapeHtml(value)
       << "</td></tr>\n";
}

// "12.30 / limit 33.50 N·m", flagged when over the limit.
void LimitRow(std::ostringstream& html, const std::string& label, const json* value, double limit,
              const std::string& unit, const std::string& where = "") {
  if (!value || !value->is_number()) {
    Row(html, label, "—");
    return;
  }
  const double v = value->get<double>();
  Row(html, label,
      FormatFixed(v, 2) + " " + unit + " (limit " + FormatFixed(limit, 2) + ")" + where,
      v > limit + 1e-9 ? "violation" : "");
}

std::string Vector3(const json* j) {
  if (!j || !j->is_array()) return "—";
  std::string out = "(";
  for (std::size_t i = 0; i < j->size(); ++i) {
    out += (i ? ", " : "") + ((*j)[i].is_number() ? FormatFixed((*j)[i].get<double>(), 3) : "?");
  }
  return out + ")";
}

std::string SummaryHtml(const RunData& run, const RunPeaks& peaks, const RunVerdict& verdict) {
  const json& s = run.summary;
  std::ostringstream html;
  html << "<header><h1>caper report: " << EscapeHtml(run.task) << "</h1>";
  if (const json* d = Find(s, "description")) html << "<p>" << EscapeHtml(Value(d)) << "</p>";
  html << "</header>\n<main>\n";
  html << "<div id=\"verdict\" class=\"banner " << verdict.level << "\" data-verdict=\""
       << verdict.level << "\">" << EscapeHtml(verdict.headline);
  if (verdict.problems.size() + verdict.warnings.size() > 0) {
    html << "<ul>";
    for (const std::string& p : verdict.problems) html << "<li>" << EscapeHtml(p) << "</li>";
    for (const std::string& w : verdict.warnings) html << "<li>" << EscapeHtml(w) << "</li>";
    html << "</ul>";
  }
  html << "</div>\n<section class=\"summary\" id=\"summary\">\n";

  html << "<table id=\"summary-task\"><caption>Task</caption>\n";
  Row(html, "task", run.task);
  if (const json* start = Find(s, "start")) {
    Row(html, "start position (m)", Vector3(Find(*start, "position")));
    Row(html, "start rotation vector (rad)", Vector3(Find(*start, "rotation_vector")));
  }
  if (const json* target = Find(s, "target")) {
    Row(html, "target position (m)", Vector3(Find(*target, "position")));
    Row(html, "target rotation vector (rad)", Vector3(Find(*target, "rotation_vector")));
  }
  if (const json* terrain = Find(s, "terrain")) {
    const json* platforms = Find(*terrain, "platforms");
    std::string list;
    if (platforms && platforms->is_array()) {
      for (const json& p : *platforms) {
        list += (list.empty() ? "" : "; ") + Value(Find(p, "name")) + " at " +
                Vector3(Find(p, "center")) + " size " + Vector3(Find(p, "size"));
      }
    }
    Row(html, "platforms", list.empty() ? "none (flat ground)" : list);
  }
  Row(html, "limits",
      FormatFixed(run.torque_limit, 1) + " N·m, " + FormatFixed(run.speed_limit, 1) + " rad/s");
  html << "</table>\n";

  html << "<table id=\"summary-plan\"><caption>Plan</caption>\n";
  if (const json* srb = Find(s, "srb")) {
    const std::string status = Value(Find(*srb, "status"));
    Row(html, "SRB timing status", status, status == "ok" ? "good" : "bad");
    const json* timings = Find(*srb, "timings_s");
    if (timings && timings->is_array()) {
      std::string list;
      double total = 0;
      for (const json& t : *timings) {
        if (!t.is_number()) continue;
        total += t.get<double>();
        list += (list.empty() ? "" : ", ") + FormatFixed(t.get<double>(), 3);
      }
      Row(html, "phase timings (s)", list + " (total " + FormatFixed(total, 3) + ")");
    }
    Row(html, "SRB solve time (s)", Value(Find(*srb, "solve_time_s")));
  } else {
    Row(html, "SRB timing", "did not run", "bad");
  }
  if (const json* fb = Find(s, "full_body")) {
    const std::string status = Value(Find(*fb, "status"));
    Row(html, "full-body status", status, status == "ok" ? "good" : "bad");
    Row(html, "full-body solve time (s)", Value(Find(*fb, "solve_time_s")));
    Row(html, "full-body iterations", Value(Find(*fb, "iterations")));
    LimitRow(html, "planned peak torque", Find(*fb, "max_torque_nm"), run.torque_limit, "N·m");
    LimitRow(html, "planned peak joint speed", Find(*fb, "max_joint_speed_rad_s"), run.speed_limit,
             "rad/s");
  } else {
    Row(html, "full-body optimization", "did not run", "bad");
  }
  html << "</table>\n";

  html << "<table id=\"summary-simulation\"><caption>Simulation</caption>\n";
  if (const json* sim = Find(s, "simulation")) {
    const json* success = Find(*sim, "success");
    const bool ok = success && success->is_boolean() && success->get<bool>();
    Row(html, "success", ok ? "yes" : "NO", ok ? "good" : "bad");
    const std::string failure = Value(Find(*sim, "failure"));
    if (!failure.empty() && failure != "—") Row(html, "failure", failure, "bad");
    Row(html, "touchdown time (s)", Value(Find(*sim, "touchdown_time_s")));
    Row(html, "final position error (m)", Value(Find(*sim, "final_position_error_m")));
    Row(html, "final yaw error (deg)", Value(Find(*sim, "final_yaw_error_deg"), 2));
    Row(html, "max tilt after landing (deg)", Value(Find(*sim, "max_tilt_after_landing_deg"), 2));
    const json* contact = Find(*sim, "body_contact");
    const bool touched = contact && contact->is_boolean() && contact->get<bool>();
    Row(html, "body contact", Value(contact), touched ? "bad" : "");
    Row(html, "real-time factor", Value(Find(*sim, "realtime_factor"), 2));
  } else {
    Row(html, "simulation", "did not run", "bad");
  }
  if (peaks.has_torque) {
    const json v = peaks.torque;
    LimitRow(html, "applied peak torque", &v, run.torque_limit, "N·m",
             ", " + peaks.torque_joint + " at " + FormatFixed(peaks.torque_time, 3) + " s");
  }
  if (peaks.has_speed) {
    const json v = peaks.speed;
    LimitRow(html, "peak joint speed", &v, run.speed_limit, "rad/s",
             ", " + peaks.speed_joint + " at " + FormatFixed(peaks.speed_time, 3) + " s");
  }
  if (peaks.has_tracking) {
    Row(html, "max joint tracking error while jumping",
        FormatFixed(peaks.tracking, 3) + " rad (" + peaks.tracking_joint + " at " +
            FormatFixed(peaks.tracking_time, 3) + " s)");
  }
  html << "</table>\n</section>\n";
  return html.str();
}

json PlotsJson(const PlotSet& plots) {
  json out = json::object();
  json time = json::array();
  for (double t : plots.time) time.push_back(Round(t));
  out["time"] = time;
  json series = json::object();
  for (const auto& [key, values] : plots.series) {
    json v = json::array();
    for (double x : values) v.push_back(Round(x));
    series[key] = v;
  }
  out["series"] = series;
  json list = json::array();
  for (const Plot& p : plots.plots) {
    json lines = json::array();
    for (const PlotLine& l : p.lines) {
      lines.push_back({{"key", l.key},
                       {"label", l.label},
                       {"color", l.color},
                       {"dash", l.dash},
                       {"step", l.step}});
    }
    json limits = json::array();
    for (const PlotLimit& l : p.limits) limits.push_back({{"value", l.value}, {"label", l.label}});
    json plot = {{"id", p.id},         {"group", p.group}, {"title", p.title},
                 {"ylabel", p.ylabel}, {"lines", lines},   {"hlines", limits}};
    if (p.fixed_y) plot["y_range"] = {p.y_min, p.y_max};
    list.push_back(plot);
  }
  out["plots"] = list;
  return out;
}

json ReplayJson(const ReplayFrames& frames) {
  json out = json::object();
  json shapes = json::array();
  for (const ReplayShape& s : frames.shapes) {
    json shape = {{"name", s.name}, {"role", s.role}, {"type", s.box ? "box" : "sphere"}};
    if (s.box) {
      shape["size"] = {s.size.x(), s.size.y(), s.size.z()};
    } else {
      shape["radius"] = s.radius;
    }
    shapes.push_back(shape);
  }
  out["shapes"] = shapes;
  json t = json::array();
  for (double x : frames.times) t.push_back(Round(x));
  out["t"] = t;
  json poses = json::array();
  for (double x : frames.poses) poses.push_back(Round(x, 1e-5));
  out["poses"] = poses;
  out["feet"] = frames.feet;
  if (!frames.forces.empty()) {
    json forces = json::array();
    for (double x : frames.forces) forces.push_back(Round(x, 1e-2));
    out["forces"] = forces;
  }
  if (!frames.mode.empty()) out["mode"] = frames.mode;
  auto path = [](const std::vector<Eigen::Vector3d>& points) {
    json p = json::array();
    for (const Eigen::Vector3d& v : points) p.push_back({Round(v.x()), Round(v.y()), Round(v.z())});
    return p;
  };
  out["camera_azimuth_deg"] = frames.SideOnAzimuthDeg();
  out["source"] = frames.source;
  out["base_path"] = path(frames.base_path);
  out["ref_path"] = path(frames.ref_path);
  return out;
}

void ReplaceOnce(std::string& text, const std::string& marker, const std::string& value) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) {
    throw std::logic_error("report template has no " + marker);
  }
  text.replace(at, marker.size(), value);
}

// Inside <script>, "</script" would end the element: in JavaScript "<\/" means the same.
std::string SafeScript(std::string script) {
  for (std::size_t at = script.find("</script"); at != std::string::npos;
       at = script.find("</script", at)) {
    script.insert(at + 1, "\\");
  }
  return script;
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    uint32_t chunk = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      chunk = (chunk << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kDigits[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

std::string RenderHtmlPage(const RunData& run, const PlotSet& plots, const ReplayFrames* frames,
                           const RunPeaks& peaks, const RunVerdict& verdict,
                           const std::vector<std::string>& png_files,
                           const std::string& snapshot_png) {
  std::string body = SummaryHtml(run, peaks, verdict);
  if (!snapshot_png.empty()) {
    body += "<h2>Motion snapshots</h2>\n<img id=\"snapshots\" class=\"snapshots\" alt=\"" +
            EscapeHtml(run.task) +
            ": the robot at evenly spaced instants\" src=\"data:image/png;base64," +
            Base64(snapshot_png) + "\">\n";
  }
  // The replay and the plots side by side on a wide screen (the replay stays in view while the
  // plots scroll), one above the other on a narrow one.
  body += "<h2>Replay and plots</h2>\n";
  body +=
      "<p class=\"note\">Drag to orbit, scroll to zoom; click a plot to move the replay "
      "there. Green outline: the target pose; dashed green: the SRB reference path; grey: "
      "the base as simulated; orange arrows: contact forces.</p>\n";
  body += "<div class=\"layout\"><div id=\"replay\"></div>";
  body += "<div id=\"plots\"></div></div>\n";
  if (!png_files.empty()) {
    body += "<p class=\"note\">The same plots as PNG (gnuplot):";
    for (const std::string& f : png_files) body += " " + EscapeHtml(f);
    body += "</p>\n";
  }
  body += "</main>\n";

  json data = json::object();
  data["task"] = run.task;
  data["verdict"] = verdict.level;
  data["plots"] = PlotsJson(plots);
  data["replay"] = frames ? ReplayJson(*frames) : json(nullptr);
  for (const char* key : {"terrain", "target", "start"}) {
    if (const json* j = Find(run.summary, key)) data[key] = *j;
  }
  // "<" only occurs inside JSON strings, where \u003c means the same: nothing can close the tag.
  std::string data_text;
  for (char c : data.dump()) {
    if (c == '<') {
      data_text += "\\u003c";
    } else {
      data_text += c;
    }
  }

  std::string page = internal::ReportTemplate();
  ReplaceOnce(page, "<!--caper:title-->", EscapeHtml("caper report: " + run.task));
  ReplaceOnce(page, "<!--caper:style-->", internal::UplotStyle() + "\n" + internal::ReportStyle());
  ReplaceOnce(page, "<!--caper:body-->", body);
  ReplaceOnce(page, "<!--caper:data-->", data_text);
  ReplaceOnce(page, "<!--caper:script-->", SafeScript(internal::ReportScript()));
  return page;
}

}  // namespace caper::report
