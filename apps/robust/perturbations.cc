#include "apps/robust/perturbations.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace caper::robust {
namespace {

// Reads one perturbation file, naming the file, line and key in every error.
class PerturbationReader {
 public:
  explicit PerturbationReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    const YAML::Mark mark = node.Mark();
    throw std::invalid_argument(
        source_ + (mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : std::string()) + ": " +
        key + ": " + what);
  }

  // The mapping's entries, each key once and every key one of `allowed`.
  void ExpectKeys(const YAML::Node& map, const std::string& path,
                  std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) Fail(map, path, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      const std::string where = path.empty() ? key : path + "." + key;
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(entry.first, where, "unknown key (expected one of: " + list + ")");
      }
      if (!seen.insert(key).second) Fail(entry.first, where, "given twice");
    }
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a number");
    double x = 0.0;
    try {
      x = node.as<double>();
    } catch (const YAML::BadConversion&) {
      Fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(x)) Fail(node, key, "expected a finite number, got " + node.Scalar());
    return x;
  }

  double NonNegative(const YAML::Node& node, const std::string& key) const {
    const double x = Number(node, key);
    if (x < 0.0) Fail(node, key, "must be >= 0, not " + node.Scalar());
    return x;
  }

  Range ReadRange(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, key, "expected [lo, hi]");
    const Range r{Number(node[0], key + "[0]"), Number(node[1], key + "[1]")};
    if (r.lo > r.hi) Fail(node, key, "lo must not exceed hi");
    return r;
  }

  // A top-level perturbation: `true`/`false`, or a mapping of its settings (then on).
  bool Switch(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) {
      try {
        return node.as<bool>();
      } catch (const YAML::BadConversion&) {
        Fail(node, key, "expected true, false or a mapping of settings");
      }
    }
    if (!node.IsMap()) Fail(node, key, "expected true, false or a mapping of settings");
    return true;
  }

 private:
  std::string source_;
};

}  // namespace

PerturbationRanges ParsePerturbations(const std::string& yaml, const std::string& source) {
  const PerturbationReader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) +
                                ": YAML syntax error: " + e.msg);
  }
  PerturbationRanges p;
  if (root.IsNull()) return p;  // an empty file: the defaults
  r.ExpectKeys(root, "",
               {"friction", "payload", "motor_strength", "latency", "sensing", "landing_height",
                "initial_pose"});
  using N = const YAML::Node&;
  const auto section = [&](const char* key, bool* on, auto read) {
    const YAML::Node node = root[key];
    if (!node) return;
    *on = r.Switch(node, key);
    if (node.IsMap()) read(node, std::string(key));
  };
  section("friction", &p.friction, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"takeoff", "landing"});
    for (const auto& [name, range] :
         {std::pair{"takeoff", &p.takeoff_friction}, std::pair{"landing", &p.landing_friction}}) {
      if (!n[name]) continue;
      *range = r.ReadRange(n[name], k + "." + name);
      if (!(range->lo > 0.0)) r.Fail(n[name], k + "." + name, "friction must be > 0");
    }
  });
  section("payload", &p.payload, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"mass_fraction", "offset_m"});
    if (n["mass_fraction"]) {
      p.payload_mass_fraction = r.ReadRange(n["mass_fraction"], k + ".mass_fraction");
      if (p.payload_mass_fraction.lo < 0.0) {
        r.Fail(n["mass_fraction"], k + ".mass_fraction", "must be >= 0");
      }
    }
    if (n["offset_m"]) p.payload_offset_m = r.NonNegative(n["offset_m"], k + ".offset_m");
  });
  section("motor_strength", &p.motor_strength, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"torque_scale"});
    if (n["torque_scale"]) {
      p.torque_scale = r.ReadRange(n["torque_scale"], k + ".torque_scale");
      if (!(p.torque_scale.lo > 0.0)) {
        r.Fail(n["torque_scale"], k + ".torque_scale", "must be > 0");
      }
    }
  });
  section("latency", &p.latency, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"seconds"});
    if (n["seconds"]) {
      p.latency_s = r.ReadRange(n["seconds"], k + ".seconds");
      if (p.latency_s.lo < 0.0) r.Fail(n["seconds"], k + ".seconds", "must be >= 0");
      if (p.latency_s.hi > 0.1) r.Fail(n["seconds"], k + ".seconds", "must be at most 0.1 s");
    }
  });
  section("sensing", &p.sensing, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k,
                 {"joint_position", "joint_velocity", "base_position", "base_rotation_deg",
                  "base_linear_velocity", "base_angular_velocity", "period_s"});
    for (const auto& [name, value] :
         {std::pair{"joint_position", &p.joint_position_sigma},
          std::pair{"joint_velocity", &p.joint_velocity_sigma},
          std::pair{"base_position", &p.base_position_sigma},
          std::pair{"base_rotation_deg", &p.base_rotation_sigma_deg},
          std::pair{"base_linear_velocity", &p.base_linear_velocity_sigma},
          std::pair{"base_angular_velocity", &p.base_angular_velocity_sigma}}) {
      if (n[name]) *value = r.NonNegative(n[name], k + "." + name);
    }
    if (n["period_s"]) {
      p.sensing_period_s = r.Number(n["period_s"], k + ".period_s");
      if (!(p.sensing_period_s >= 1e-4 && p.sensing_period_s <= 1.0)) {
        r.Fail(n["period_s"], k + ".period_s", "must be in [0.0001, 1] s");
      }
    }
  });
  section("landing_height", &p.landing_height, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"meters"});
    if (n["meters"]) {
      p.landing_height_m = r.ReadRange(n["meters"], k + ".meters");
      if (std::abs(p.landing_height_m.lo) > 0.5 || std::abs(p.landing_height_m.hi) > 0.5) {
        r.Fail(n["meters"], k + ".meters", "must be within ±0.5 m");
      }
    }
  });
  section("initial_pose", &p.initial_pose, [&](N n, const std::string& k) {
    r.ExpectKeys(n, k, {"position_m", "heading_deg"});
    if (n["position_m"]) p.initial_position_m = r.NonNegative(n["position_m"], k + ".position_m");
    if (n["heading_deg"]) {
      p.initial_heading_deg = r.NonNegative(n["heading_deg"], k + ".heading_deg");
    }
  });
  return p;
}

PerturbationRanges LoadPerturbations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the perturbation file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParsePerturbations(text.str(), path);
}

nlohmann::ordered_json PerturbationsToJson(const PerturbationRanges& p) {
  const auto range = [](const Range& r) { return nlohmann::ordered_json::array({r.lo, r.hi}); };
  nlohmann::ordered_json j;
  j["friction"] = {{"on", p.friction},
                   {"takeoff", range(p.takeoff_friction)},
                   {"landing", range(p.landing_friction)}};
  j["payload"] = {{"on", p.payload},
                  {"mass_fraction", range(p.payload_mass_fraction)},
                  {"offset_m", p.payload_offset_m}};
  j["motor_strength"] = {{"on", p.motor_strength}, {"torque_scale", range(p.torque_scale)}};
  j["latency"] = {{"on", p.latency}, {"seconds", range(p.latency_s)}};
  j["sensing"] = {{"on", p.sensing},
                  {"joint_position", p.joint_position_sigma},
                  {"joint_velocity", p.joint_velocity_sigma},
                  {"base_position", p.base_position_sigma},
                  {"base_rotation_deg", p.base_rotation_sigma_deg},
                  {"base_linear_velocity", p.base_linear_velocity_sigma},
                  {"base_angular_velocity", p.base_angular_velocity_sigma},
                  {"period_s", p.sensing_period_s}};
  j["landing_height"] = {{"on", p.landing_height}, {"meters", range(p.landing_height_m)}};
  j["initial_pose"] = {{"on", p.initial_pose},
                       {"position_m", p.initial_position_m},
                       {"heading_deg", p.initial_heading_deg}};
  return j;
}

}  // namespace caper::robust
