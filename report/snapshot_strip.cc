#include "report/snapshot_strip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "report/gnuplot_writer.h"

namespace caper::report {
namespace {

struct Primitive {
  std::vector<Eigen::Vector2d> points;  // a polygon, or the centre of a circle
  double radius = 0;                    // > 0: a circle
  double depth = 0;                     // along the view direction: larger is farther
  Eigen::Vector3d color;
  bool terrain = false;
};

Eigen::Vector3d RoleColor(const std::string& role) {
  auto rgb = [](int hex) -> Eigen::Vector3d {
    return Eigen::Vector3d((hex >> 16) & 255, (hex >> 8) & 255, hex & 255) / 255.0;
  };
  if (role == "trunk") return rgb(0x3b6ea8);
  if (role == "thigh") return rgb(0x4f8fd1);
  if (role == "calf") return rgb(0x7fb3e6);
  if (role == "knee") return rgb(0x2b4f7a);
  if (role == "foot") return rgb(0x222222);
  return rgb(0x888888);
}

std::string Hex(const Eigen::Vector3d& c) {
  char text[8];
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", byte(c.x()), byte(c.y()), byte(c.z()));
  return text;
}

class Camera {
 public:
  Camera(double azimuth_deg, double elevation_deg) {
    const double az = azimuth_deg * std::numbers::pi / 180;
    const double el = elevation_deg * std::numbers::pi / 180;
    to_camera_ = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const Eigen::Vector3d forward = -to_camera_;
    right_ = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    up_ = right_.cross(forward);
    light_ = (0.4 * right_ + 0.8 * up_ + 0.5 * to_camera_).normalized();
  }
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const { return {p.dot(right_), p.dot(up_)}; }
  double Depth(const Eigen::Vector3d& p) const { return -p.dot(to_camera_); }
  bool Faces(const Eigen::Vector3d& normal) const { return normal.dot(to_camera_) > 1e-9; }
  double Shade(const Eigen::Vector3d& normal) const {
    return 0.55 + 0.45 * std::max(0.0, normal.dot(light_));
  }

 private:
  Eigen::Vector3d to_camera_, right_, up_, light_;
};

// The visible faces of a box (centre, rotation, edge lengths).
void AddBox(const Camera& camera, const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation,
            const Eigen::Vector3d& size, const Eigen::Vector3d& color, bool terrain,
            std::vector<Primitive>& out) {
  const Eigen::Vector3d half = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const Eigen::Vector3d normal = sign * rotation.col(axis);
      if (!camera.Faces(normal)) continue;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      Primitive face;
      face.terrain = terrain;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      const std::array<std::array<int, 2>, 4> corners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
      for (const auto& c : corners) {
        Eigen::Vector3d local = Eigen::Vector3d::Zero();
        local[axis] = sign * half[axis];
        local[u] = c[0] * half[u];
        local[v] = c[1] * half[v];
        const Eigen::Vector3d world = center + rotation * local;
        centroid += world / 4;
        face.points.push_back(camera.Project(world));
      }
      face.depth = camera.Depth(centroid);
      face.color = color * camera.Shade(normal);
      out.push_back(face);
    }
  }
}

}  // namespace

std::string SnapshotStripScript(const ReplayFrames& frames, const RunData& run,
                                const std::string& png_path, const SnapshotStripOptions& options) {
  if (frames.num_frames() == 0) throw std::invalid_argument("SnapshotStripScript: no frames");
  if (options.count < 1) throw std::invalid_argument("SnapshotStripScript: count must be >= 1");
  const Camera camera(
      std::isnan(options.azimuth_deg) ? frames.SideOnAzimuthDeg() : options.azimuth_deg,
      options.elevation_deg);
  const int count = std::min(options.count, frames.num_frames());

  // The world window shared by every panel: the robot's travel with a margin, and the platforms.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (int f = 0; f < frames.num_frames(); ++f) {
    for (std::size_t s = 0; s < frames.shapes.size(); ++s) {
      low = low.cwiseMin(frames.Position(f, static_cast<int>(s)));
      high = high.cwiseMax(frames.Position(f, static_cast<int>(s)));
    }
  }
  low -= Eigen::Vector3d(0.25, 0.2, 0);
  high += Eigen::Vector3d(0.25, 0.2, 0.1);
  low.z() = std::min(low.z(), 0.0);

  std::vector<Primitive> terrain;
  {
    // The ground as a thin slab under the window, so it shows as a surface with a front edge.
    const Eigen::Vector3d center((low.x() + high.x()) / 2, (low.y() + high.y()) / 2, -0.01);
    const Eigen::Vector3d size(high.x() - low.x(), high.y() - low.y(), 0.02);
    AddBox(camera, center, Eigen::Matrix3d::Identity(), size, Eigen::Vector3d(0.86, 0.88, 0.9),
           true, terrain);
  }
  if (run.summary.contains("terrain") && run.summary["terrain"].is_object() &&
      run.summary["terrain"].contains("platforms") &&
      run.summary["terrain"]["platforms"].is_array()) {
    for (const auto& p : run.summary["terrain"]["platforms"]) {
      try {
        const auto c = p.at("center").get<std::array<double, 3>>();
        const auto s = p.at("size").get<std::array<double, 3>>();
        AddBox(camera, {c[0], c[1], c[2]}, Eigen::Matrix3d::Identity(), {s[0], s[1], s[2]},
               Eigen::Vector3d(0.69, 0.55, 0.34), true, terrain);
      } catch (const std::exception&) {
        // A malformed platform is skipped here; the HTML summary lists the terrain as given.
      }
    }
  }

  std::vector<std::vector<Primitive>> panels;
  std::vector<double> panel_times;
  Eigen::Vector2d view_low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d view_high = -view_low;
  for (int k = 0; k < count; ++k) {
    const int f = count == 1
                      ? 0
                      : static_cast<int>(std::lround(static_cast<double>(k) *
                                                     (frames.num_frames() - 1) / (count - 1)));
    std::vector<Primitive> robot;
    for (std::size_t s = 0; s < frames.shapes.size(); ++s) {
      const ReplayShape& shape = frames.shapes[s];
      const Eigen::Vector3d p = frames.Position(f, static_cast<int>(s));
      const Eigen::Vector3d color = RoleColor(shape.role);
      if (shape.box) {
        AddBox(camera, p, frames.Rotation(f, static_cast<int>(s)), shape.size, color, false, robot);
      } else {
        Primitive circle;
        circle.points = {camera.Project(p)};
        circle.radius = shape.radius;
        circle.depth = camera.Depth(p) - shape.radius;
        circle.color = color;
        robot.push_back(circle);
      }
    }
    std::sort(robot.begin(), robot.end(),
              [](const Primitive& a, const Primitive& b) { return a.depth > b.depth; });
    std::vector<Primitive> panel = terrain;
    panel.insert(panel.end(), robot.begin(), robot.end());
    for (const Primitive& prim : panel) {
      for (const Eigen::Vector2d& q : prim.points) {
        view_low = view_low.cwiseMin(q - Eigen::Vector2d::Constant(prim.radius));
        view_high = view_high.cwiseMax(q + Eigen::Vector2d::Constant(prim.radius));
      }
    }
    panels.push_back(panel);
    panel_times.push_back(frames.times[f]);
  }

  const double width = view_high.x() - view_low.x();
  const double height = view_high.y() - view_low.y() + 0.08;  // room for the time label
  const double pitch = width * 1.04;
  const int panel_px = options.panel_width_px;
  const int image_w = panel_px * count;
  const int image_h = std::clamp(static_cast<int>(panel_px * height / width) + 40, 120, 2000);

  std::ostringstream gp;
  gp.precision(5);
  gp << "# The motion-snapshot strip (report/snapshot_strip.cc).\n"
     << "set terminal pngcairo size " << image_w << "," << image_h
     << " noenhanced font 'Sans,11' background '#ffffff'\n"
     << "set output " << GnuplotString(png_path) << "\n"
     << "unset border; unset tics; unset key; unset xlabel; unset ylabel; unset title\n"
     << "unset object; unset label\n"
     << "set margins 0,0,0,2\n"
     << "set title " << GnuplotString(run.task + ": motion snapshots") << " font 'Sans,13'\n"
     << "set size ratio -1\n"
     << "set xrange [" << view_low.x() << ":" << view_low.x() + pitch * count << "]\n"
     << "set yrange [" << view_low.y() << ":" << view_low.y() + height << "]\n";
  int tag = 1;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double dx = pitch * k;
    for (const Primitive& prim : panels[k]) {
      const std::string border = prim.terrain ? "#9aa3ab" : "#1c2833";
      if (prim.radius > 0) {
        gp << "set object " << tag++ << " circle at " << prim.points[0].x() + dx << ","
           << prim.points[0].y() << " size " << prim.radius << " fc rgb '" << Hex(prim.color)
           << "' fs solid 1.0 border lc rgb '" << border << "' lw 0.5\n";
        continue;
      }
      gp << "set object " << tag++ << " polygon from ";
      for (std::size_t i = 0; i <= prim.points.size(); ++i) {
        const Eigen::Vector2d& q = prim.points[i % prim.points.size()];
        gp << (i ? " to " : "") << q.x() + dx << "," << q.y();
      }
      gp << " fc rgb '" << Hex(prim.color) << "' fs solid 1.0 border lc rgb '" << border
         << "' lw 0.5\n";
    }
    char label[64];
    std::snprintf(label, sizeof(label), "t = %.2f s", panel_times[k]);
    gp << "set label " << k + 1 << " '" << label << "' at " << view_low.x() + dx + width / 2 << ","
       << view_high.y() + 0.04 << " center font 'Sans,11'\n";
  }
  // Objects are drawn with a plot; one invisible point outside the ranges gives gnuplot one.
  gp << "plot '-' using 1:2 with dots lc rgb '#ffffff' notitle\n"
     << view_low.x() - 1 << " " << view_low.y() - 1 << "\ne\n"
     << "unset object; unset label; set size noratio; set autoscale; set border; set tics\n"
     << "set margins -1,-1,-1,-1; unset title\n";
  return gp.str();
}

}  // namespace caper::report
