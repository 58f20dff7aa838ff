#include "optimization/jump_task/jump_task_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "framework/common/find_resource.h"
#include "optimization/jump_task/jump_task_validator.h"

namespace caper::opt {
namespace {

// Reads one document and turns every problem into `<source>:<line>: <path>: <what>`.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& what) const {
    std::string where = source_;
    if (mark.line >= 0) where += ":" + std::to_string(mark.line + 1);
    throw std::invalid_argument(where + ": " + (path.empty() ? "" : path + ": ") + what);
  }

  static std::string Child(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Item(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  // `node` must be a mapping whose keys are all in `allowed`.
  void ExpectKeys(const YAML::Node& node, const std::string& path,
                  std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) Fail(node.Mark(), path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) ==
          allowed.end()) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(kv.first.Mark(), Child(path, key), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node Required(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node child = map[key];
    if (!child) Fail(map.Mark(), path, std::string("missing required key '") + key + "'");
    return child;
  }

  double Number(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(node.Mark(), path, "expected a number");
    double x = 0.0;
    try {
      x = node.as<double>();
    } catch (const YAML::BadConversion&) {
      Fail(node.Mark(), path, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(x))
      Fail(node.Mark(), path, "expected a finite number, got " + node.Scalar());
    return x;
  }

  int Integer(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(node.Mark(), path, "expected an integer");
    try {
      return node.as<int>();
    } catch (const YAML::BadConversion&) {
      Fail(node.Mark(), path, "expected an integer, got '" + node.Scalar() + "'");
    }
  }

  bool Boolean(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(node.Mark(), path, "expected true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::BadConversion&) {
      Fail(node.Mark(), path, "expected true or false, got '" + node.Scalar() + "'");
    }
  }

  std::string String(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(node.Mark(), path, "expected a string");
    return node.Scalar();
  }

  const YAML::Node& Sequence(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence()) Fail(node.Mark(), path, "expected a list");
    if (node.size() > static_cast<size_t>(kMaxListLength)) {
      Fail(node.Mark(), path,
           "a list of " + std::to_string(node.size()) + " items, over the limit of " +
               std::to_string(kMaxListLength));
    }
    return node;
  }

  // Every mapping in the tree under `node` has distinct keys (yaml-cpp keeps both entries of a
  // repeated key, and a lookup finds the first: the second would be ignored without a word).
  void ExpectDistinctKeys(const YAML::Node& node, const std::string& path) const {
    if (node.IsMap()) {
      std::set<std::string> keys;
      for (const auto& kv : node) {
        const std::string key = kv.first.Scalar();
        if (!keys.insert(key).second) Fail(kv.first.Mark(), Child(path, key), "key given twice");
        ExpectDistinctKeys(kv.second, Child(path, key));
      }
    } else if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) ExpectDistinctKeys(node[i], Item(path, i));
    }
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& path) const {
    std::vector<double> out;
    for (size_t i = 0; i < Sequence(node, path).size(); ++i) {
      out.push_back(Number(node[i], Item(path, i)));
    }
    return out;
  }

  std::vector<std::string> Strings(const YAML::Node& node, const std::string& path) const {
    std::vector<std::string> out;
    for (size_t i = 0; i < Sequence(node, path).size(); ++i) {
      out.push_back(String(node[i], Item(path, i)));
    }
    return out;
  }

  std::vector<double> FixedNumbers(const YAML::Node& node, const std::string& path, size_t n,
                                   const char* what) const {
    std::vector<double> v = Numbers(node, path);
    if (v.size() != n) {
      Fail(node.Mark(), path,
           std::string("expected ") + what + ", got " + std::to_string(v.size()) + " number(s)");
    }
    return v;
  }

  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& path) const {
    const std::vector<double> v = FixedNumbers(node, path, 3, "3 numbers [x, y, z]");
    return {v[0], v[1], v[2]};
  }

  // [min, max]; the order is checked by the validator, which knows what the bounds mean.
  std::pair<double, double> Range(const YAML::Node& node, const std::string& path) const {
    const std::vector<double> v = FixedNumbers(node, path, 2, "2 numbers [min, max]");
    return {v[0], v[1]};
  }

  // Optional child: calls `read(child, child_path)` when present.
  template <typename F>
  void IfPresent(const YAML::Node& map, const std::string& path, const char* key, F read) const {
    const YAML::Node child = map[key];
    if (child) read(child, Child(path, key));
  }

 private:
  std::string source_;
};

void ReadPose(const Reader& r, const YAML::Node& node, const std::string& path,
              Eigen::Vector3d* position, Eigen::Vector3d* rotation_vector) {
  r.ExpectKeys(node, path, {"position", "rotation_vector", "rotation_vector_deg"});
  *position = r.Vector3(r.Required(node, path, "position"), Reader::Child(path, "position"));
  if (node["rotation_vector"] && node["rotation_vector_deg"]) {
    r.Fail(node["rotation_vector_deg"].Mark(), Reader::Child(path, "rotation_vector_deg"),
           "give rotation_vector or rotation_vector_deg, not both");
  }
  *rotation_vector = Eigen::Vector3d::Zero();
  r.IfPresent(node, path, "rotation_vector", [&](const YAML::Node& n, const std::string& p) {
    *rotation_vector = r.Vector3(n, p);
  });
  r.IfPresent(node, path, "rotation_vector_deg", [&](const YAML::Node& n, const std::string& p) {
    *rotation_vector = r.Vector3(n, p) * (std::numbers::pi / 180.0);
  });
}

Platform ReadPlatform(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.ExpectKeys(node, path, {"name", "center", "size"});
  Platform p;
  p.name = r.String(r.Required(node, path, "name"), Reader::Child(path, "name"));
  p.center = r.Vector3(r.Required(node, path, "center"), Reader::Child(path, "center"));
  p.size = r.Vector3(r.Required(node, path, "size"), Reader::Child(path, "size"));
  return p;
}

ContactPhase ReadPhase(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.ExpectKeys(node, path, {"name", "feet", "knots", "duration", "initial"});
  ContactPhase ph;
  ph.name = r.String(r.Required(node, path, "name"), Reader::Child(path, "name"));
  ph.stance_feet = r.Strings(r.Required(node, path, "feet"), Reader::Child(path, "feet"));
  ph.knots = r.Integer(r.Required(node, path, "knots"), Reader::Child(path, "knots"));
  std::tie(ph.min_duration, ph.max_duration) =
      r.Range(r.Required(node, path, "duration"), Reader::Child(path, "duration"));
  ph.initial_duration = 0.5 * (ph.min_duration + ph.max_duration);
  r.IfPresent(node, path, "initial", [&](const YAML::Node& n, const std::string& p) {
    ph.initial_duration = r.Number(n, p);
  });
  return ph;
}

FootWorkspace ReadWorkspace(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.ExpectKeys(node, path, {"foot", "center", "radius"});
  FootWorkspace ws;
  ws.foot = r.String(r.Required(node, path, "foot"), Reader::Child(path, "foot"));
  ws.center = r.Vector3(r.Required(node, path, "center"), Reader::Child(path, "center"));
  ws.radius = r.Number(r.Required(node, path, "radius"), Reader::Child(path, "radius"));
  return ws;
}

void ReadFullBody(const Reader& r, const YAML::Node& node, const std::string& path,
                  FullBodySettings* fb) {
  r.ExpectKeys(node, path,
               {"pre_landing_knots", "final_joint_angles", "weights", "min_normal_force",
                "joint_friction", "dt", "phase_dt", "momentum_transcription", "rolling_contact",
                "effort_fraction", "speed_fraction"});
  using N = const YAML::Node&;
  using P = const std::string&;
  r.IfPresent(node, path, "pre_landing_knots",
              [&](N n, P p) { fb->pre_landing_knots = r.Integer(n, p); });
  r.IfPresent(node, path, "final_joint_angles",
              [&](N n, P p) { fb->final_joint_angles = r.Numbers(n, p); });
  r.IfPresent(node, path, "min_normal_force",
              [&](N n, P p) { fb->min_normal_force = r.Number(n, p); });
  r.IfPresent(node, path, "joint_friction",
              [&](N n, P p) { fb->joint_friction = r.Boolean(n, p); });
  r.IfPresent(node, path, "dt", [&](N n, P p) { fb->dt = r.Number(n, p); });
  r.IfPresent(node, path, "phase_dt", [&](N n, P p) {
    if (!n.IsMap()) r.Fail(n.Mark(), p, "expected a mapping of phase names to steps (s)");
    for (const auto& kv : n) {
      const std::string phase = kv.first.Scalar();
      fb->phase_dt.emplace_back(phase, r.Number(kv.second, Reader::Child(p, phase)));
    }
  });
  r.IfPresent(node, path, "momentum_transcription",
              [&](N n, P p) { fb->momentum_transcription = r.Boolean(n, p); });
  r.IfPresent(node, path, "rolling_contact",
              [&](N n, P p) { fb->rolling_contact = r.Boolean(n, p); });
  r.IfPresent(node, path, "effort_fraction",
              [&](N n, P p) { fb->effort_fraction = r.Number(n, p); });
  r.IfPresent(node, path, "speed_fraction", [&](N n, P p) { fb->speed_fraction = r.Number(n, p); });
  r.IfPresent(node, path, "weights", [&](N w, P wp) {
    r.ExpectKeys(w, wp, {"configuration", "torque", "terminal"});
    r.IfPresent(w, wp, "configuration",
                [&](N n, P p) { fb->weight_configuration = r.Number(n, p); });
    r.IfPresent(w, wp, "torque", [&](N n, P p) { fb->weight_torque = r.Number(n, p); });
    r.IfPresent(w, wp, "terminal", [&](N n, P p) { fb->weight_terminal = r.Number(n, p); });
  });
}

JumpTask ReadTask(const Reader& r, const YAML::Node& root) {
  using N = const YAML::Node&;
  using P = const std::string&;
  const std::string top;
  r.ExpectKeys(root, top,
               {"name", "description", "robot", "feet", "start", "target", "platforms", "schedule",
                "total_time", "friction", "normal_force", "clearance", "foot_workspaces", "weights",
                "taylor_exponential", "full_body"});
  JumpTask t;
  t.name = r.String(r.Required(root, top, "name"), "name");
  r.IfPresent(root, top, "description", [&](N n, P p) { t.description = r.String(n, p); });
  r.IfPresent(root, top, "robot", [&](N n, P p) { t.robot = r.String(n, p); });
  r.IfPresent(root, top, "feet", [&](N n, P p) { t.feet = r.Strings(n, p); });
  ReadPose(r, r.Required(root, top, "start"), "start", &t.start_position, &t.start_rotation_vector);
  ReadPose(r, r.Required(root, top, "target"), "target", &t.target_position,
           &t.target_rotation_vector);
  r.IfPresent(root, top, "platforms", [&](N n, P p) {
    for (size_t i = 0; i < r.Sequence(n, p).size(); ++i) {
      t.platforms.push_back(ReadPlatform(r, n[i], Reader::Item(p, i)));
    }
  });
  const YAML::Node schedule = r.Required(root, top, "schedule");
  for (size_t i = 0; i < r.Sequence(schedule, "schedule").size(); ++i) {
    t.phases.push_back(ReadPhase(r, schedule[i], Reader::Item("schedule", i)));
  }
  std::tie(t.min_total_time, t.max_total_time) =
      r.Range(r.Required(root, top, "total_time"), "total_time");
  r.IfPresent(root, top, "friction", [&](N n, P p) { t.friction = r.Number(n, p); });
  r.IfPresent(root, top, "normal_force",
              [&](N n, P p) { std::tie(t.min_normal_force, t.max_normal_force) = r.Range(n, p); });
  r.IfPresent(root, top, "clearance", [&](N c, P cp) {
    r.ExpectKeys(c, cp, {"body", "foot"});
    r.IfPresent(c, cp, "body", [&](N n, P p) { t.min_body_clearance = r.Number(n, p); });
    r.IfPresent(c, cp, "foot", [&](N n, P p) { t.min_foot_clearance = r.Number(n, p); });
  });
  r.IfPresent(root, top, "foot_workspaces", [&](N n, P p) {
    for (size_t i = 0; i < r.Sequence(n, p).size(); ++i) {
      t.foot_workspaces.push_back(ReadWorkspace(r, n[i], Reader::Item(p, i)));
    }
  });
  r.IfPresent(root, top, "weights", [&](N w, P wp) {
    r.ExpectKeys(w, wp, {"angular_velocity", "force", "rotation", "touchdown_velocity"});
    r.IfPresent(w, wp, "angular_velocity",
                [&](N n, P p) { t.srb_weights.angular_velocity = r.Number(n, p); });
    r.IfPresent(w, wp, "force", [&](N n, P p) { t.srb_weights.force = r.Number(n, p); });
    r.IfPresent(w, wp, "rotation", [&](N n, P p) { t.srb_weights.rotation = r.Number(n, p); });
    r.IfPresent(w, wp, "touchdown_velocity",
                [&](N n, P p) { t.srb_weights.touchdown_velocity = r.Number(n, p); });
  });
  r.IfPresent(root, top, "taylor_exponential",
              [&](N n, P p) { t.taylor_exponential = r.Boolean(n, p); });
  r.IfPresent(root, top, "full_body", [&](N n, P p) { ReadFullBody(r, n, p, &t.full_body); });
  return t;
}

// The mark of the deepest node along a validator key path like "schedule[1].feet[0]".
YAML::Mark MarkOf(const YAML::Node& root, const std::string& key) {
  YAML::Node node = root;
  YAML::Mark mark = root.Mark();
  size_t pos = 0;
  while (pos < key.size()) {
    YAML::Node next;
    if (key[pos] == '[') {
      const size_t end = key.find(']', pos);
      const YAML::Node& seq = node;
      if (!seq.IsSequence() || end == std::string::npos) break;
      const size_t i = std::stoul(key.substr(pos + 1, end - pos - 1));
      if (i >= seq.size()) break;
      next = seq[i];
      pos = end + 1;
    } else {
      if (key[pos] == '.') ++pos;
      const size_t end = std::min(key.find('.', pos), key.find('[', pos));
      const std::string name = key.substr(pos, end - pos);
      const YAML::Node& map = node;  // const: a lookup must not insert the key
      if (!map.IsMap() || !map[name]) break;
      next = map[name];
      pos = end == std::string::npos ? key.size() : end;
    }
    node.reset(next);
    mark = node.Mark();
  }
  return mark;
}

std::string TasksDir() { return FindResource("tasks"); }

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

JumpTask ParseJumpTask(const std::string& yaml_text, const std::string& source_name) {
  const Reader reader(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    reader.Fail(e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    YAML::Mark mark = root.Mark();
    if (mark.line < 0) mark.line = 0;
    reader.Fail(mark, "", "expected a mapping of task keys at the top level");
  }
  reader.ExpectDistinctKeys(root, "");
  JumpTask task = ReadTask(reader, root);
  task.source = source_name;
  if (auto problem = FindJumpTaskProblem(task)) {
    reader.Fail(MarkOf(root, problem->key), problem->key, problem->message);
  }
  return task;
}

JumpTask LoadJumpTask(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > static_cast<std::uintmax_t>(kMaxTaskFileBytes)) {
    throw std::invalid_argument(path + ": the task file has " + std::to_string(bytes) +
                                " bytes, over the limit of " + std::to_string(kMaxTaskFileBytes));
  }
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the task file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseJumpTask(text.str(), path);
}

std::vector<std::string> BuiltinTaskNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(TasksDir(), ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string BuiltinTaskPath(const std::string& name) {
  const std::vector<std::string> names = BuiltinTaskNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw std::invalid_argument("unknown built-in task '" + name +
                                "' (built-in: " + JoinNames(names) + ")");
  }
  return (std::filesystem::path(TasksDir()) / (name + ".yaml")).string();
}

JumpTask LoadTask(const std::string& name_or_path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name_or_path, ec)) return LoadJumpTask(name_or_path);
  const std::vector<std::string> names = BuiltinTaskNames();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    return LoadJumpTask(BuiltinTaskPath(name_or_path));
  }
  throw std::invalid_argument("'" + name_or_path +
                              "' is neither a task file nor a built-in task (" + JoinNames(names) +
                              ")");
}

}  // namespace caper::opt
