#include "optimization/jump_task/jump_task_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "optimization/jump_task/jump_task_validator.h"

namespace caper::opt {
namespace {

constexpr double kPi = std::numbers::pi;

// A small valid task; each bad-input test edits one line of it. Line numbers matter below.
const char* const kValid =
    "name: hop\n"                                                                            // 1
    "description: a small hop\n"                                                             // 2
    "feet: [FL, FR]\n"                                                                       // 3
    "start: {position: [0, 0, 0.3]}\n"                                                       // 4
    "target:\n"                                                                              // 5
    "  position: [0.5, 0, 0.3]\n"                                                            // 6
    "  rotation_vector_deg: [0, 0, 90]\n"                                                    // 7
    "platforms:\n"                                                                           // 8
    "  - {name: step, center: [2, 0, 0.1], size: [1, 1, 0.2]}\n"                             // 9
    "schedule:\n"                                                                            // 10
    "  - {name: both, feet: [FL, FR], knots: 10, duration: [0.2, 0.6], initial: 0.4}\n"      // 11
    "  - {name: left, feet: [FL], knots: 5, duration: [0.1, 0.3]}\n"                         // 12
    "  - {name: flight, feet: [], knots: 8, duration: [0.1, 0.5], initial: 0.25}\n"          // 13
    "total_time: [0.5, 1.2]\n"                                                               // 14
    "friction: 0.8\n"                                                                        // 15
    "normal_force: [2, 100]\n"                                                               // 16
    "clearance: {body: 0.05, foot: 0.01}\n"                                                  // 17
    "foot_workspaces:\n"                                                                     // 18
    "  - {foot: FL, center: [0, 0.1, -0.3], radius: 0.1}\n"                                  // 19
    "  - {foot: FR, center: [0, -0.1, -0.3], radius: 0.1}\n"                                 // 20
    "weights: {angular_velocity: 2, force: 0.001, rotation: 20, touchdown_velocity: 0.4}\n"  // 21
    "taylor_exponential: true\n"                                                             // 22
    "full_body:\n"                                                                           // 23
    "  pre_landing_knots: 7\n"                                                               // 24
    "  final_joint_angles: [0.1, 0.2, 0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0.4]\n"                   // 25
    "  weights: {configuration: 3, torque: 0.01, terminal: 30}\n"                            // 26
    "  min_normal_force: 4\n"                                                                // 27
    "  joint_friction: true\n"                                                               // 28
    "  dt: 0.005\n"                                                                          // 29
    "  momentum_transcription: false\n"                                                      // 30
    "  rolling_contact: false\n";                                                            // 31

// kValid with line `line` (1-based) replaced by `text` ("" deletes nothing: it blanks the line).
std::string WithLine(int line, const std::string& text) {
  std::string out;
  int n = 1;
  for (const char* p = kValid; *p != '\0'; ++n) {
    const char* end = p;
    while (*end != '\n' && *end != '\0') ++end;
    out += (n == line ? text : std::string(p, end)) + "\n";
    p = *end == '\0' ? end : end + 1;
  }
  return out;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseJumpTask(yaml, "t.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JumpTaskLoaderTest, RoundTripsEveryField) {
  const JumpTask t = ParseJumpTask(kValid, "inline.yaml");
  EXPECT_EQ(t.name, "hop");
  EXPECT_EQ(t.description, "a small hop");
  EXPECT_EQ(t.source, "inline.yaml");
  EXPECT_EQ(t.robot, "a1");  // default
  EXPECT_EQ(t.feet, (std::vector<std::string>{"FL", "FR"}));
  EXPECT_EQ(t.start_position, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_EQ(t.start_rotation_vector, Eigen::Vector3d::Zero());
  EXPECT_EQ(t.target_position, Eigen::Vector3d(0.5, 0, 0.3));
  EXPECT_NEAR(t.target_rotation_vector.z(), kPi / 2, 1e-15);
  EXPECT_EQ(t.target_rotation_vector.head<2>(), Eigen::Vector2d::Zero());
  ASSERT_EQ(t.platforms.size(), 1u);
  EXPECT_EQ(t.platforms[0].name, "step");
  EXPECT_EQ(t.platforms[0].center, Eigen::Vector3d(2, 0, 0.1));
  EXPECT_EQ(t.platforms[0].size, Eigen::Vector3d(1, 1, 0.2));
  ASSERT_EQ(t.phases.size(), 3u);
  EXPECT_EQ(t.phases[0].name, "both");
  EXPECT_EQ(t.phases[0].stance_feet, (std::vector<std::string>{"FL", "FR"}));
  EXPECT_EQ(t.phases[0].knots, 10);
  EXPECT_EQ(t.phases[0].min_duration, 0.2);
  EXPECT_EQ(t.phases[0].max_duration, 0.6);
  EXPECT_EQ(t.phases[0].initial_duration, 0.4);
  EXPECT_EQ(t.phases[1].stance_feet, (std::vector<std::string>{"FL"}));
  EXPECT_DOUBLE_EQ(t.phases[1].initial_duration, 0.2);  // midpoint when not given
  EXPECT_TRUE(t.phases[2].stance_feet.empty());
  EXPECT_EQ(t.phases[2].knots, 8);
  EXPECT_EQ(t.total_knots(), 23);
  EXPECT_EQ(t.min_total_time, 0.5);
  EXPECT_EQ(t.max_total_time, 1.2);
  EXPECT_EQ(t.friction, 0.8);
  EXPECT_EQ(t.min_normal_force, 2.0);
  EXPECT_EQ(t.max_normal_force, 100.0);
  EXPECT_EQ(t.min_body_clearance, 0.05);
  EXPECT_EQ(t.min_foot_clearance, 0.01);
  ASSERT_EQ(t.foot_workspaces.size(), 2u);
  EXPECT_EQ(t.foot_workspaces[1].foot, "FR");
  EXPECT_EQ(t.foot_workspaces[1].center, Eigen::Vector3d(0, -0.1, -0.3));
  EXPECT_EQ(t.foot_workspaces[1].radius, 0.1);
  EXPECT_EQ(t.srb_weights.angular_velocity, 2.0);
  EXPECT_EQ(t.srb_weights.force, 0.001);
  EXPECT_EQ(t.srb_weights.rotation, 20.0);
  EXPECT_EQ(t.srb_weights.touchdown_velocity, 0.4);
  EXPECT_TRUE(t.taylor_exponential);
  EXPECT_EQ(t.full_body.pre_landing_knots, 7);
  EXPECT_EQ(t.full_body.final_joint_angles,
            (std::vector<double>{0.1, 0.2, 0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0.4}));
  EXPECT_EQ(t.full_body.weight_configuration, 3.0);
  EXPECT_EQ(t.full_body.weight_torque, 0.01);
  EXPECT_EQ(t.full_body.weight_terminal, 30.0);
  EXPECT_EQ(t.full_body.min_normal_force, 4.0);
  EXPECT_TRUE(t.full_body.joint_friction);
  EXPECT_EQ(t.full_body.dt, 0.005);
  EXPECT_FALSE(t.full_body.momentum_transcription);  // the default is true
  EXPECT_FALSE(t.full_body.rolling_contact);         // the default is true
}

TEST(JumpTaskLoaderTest, OptionalKeysTakeTheStructDefaults) {
  const JumpTask t = ParseJumpTask(
      "name: min\n"
      "start: {position: [0, 0, 0.3]}\n"
      "target: {position: [0.2, 0, 0.3], rotation_vector: [0.5, 0, 0]}\n"
      "schedule:\n"
      "  - {name: four, feet: [FR, FL, RR, RL], knots: 3, duration: [0.2, 0.4]}\n"
      "  - {name: flight, feet: [], knots: 2, duration: [0.1, 0.3]}\n"
      "total_time: [0.3, 0.7]\n",
      "min.yaml");
  const JumpTask d;
  EXPECT_EQ(t.feet, d.feet);
  EXPECT_EQ(t.robot, d.robot);
  EXPECT_EQ(t.target_rotation_vector, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(t.friction, d.friction);
  EXPECT_EQ(t.min_normal_force, d.min_normal_force);
  EXPECT_EQ(t.max_normal_force, d.max_normal_force);
  EXPECT_EQ(t.min_body_clearance, d.min_body_clearance);
  EXPECT_EQ(t.srb_weights.rotation, d.srb_weights.rotation);
  EXPECT_EQ(t.taylor_exponential, d.taylor_exponential);
  EXPECT_EQ(t.full_body.weight_terminal, d.full_body.weight_terminal);
  EXPECT_EQ(t.full_body.dt, 0.01);
  EXPECT_TRUE(t.full_body.momentum_transcription);
  EXPECT_TRUE(t.full_body.rolling_contact);
  EXPECT_TRUE(t.platforms.empty());
  EXPECT_TRUE(t.foot_workspaces.empty());
}

TEST(JumpTaskLoaderTest, BadInputNamesFileLineAndKey) {
  struct Case {
    int line;
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {11, "  - {name: both, feet: [FL, FR], knots: 0, duration: [0.2, 0.6]}",
       "t.yaml:11: schedule[0].knots: must be in [1, 1000], got 0"},
      {12, "  - {name: left, feet: [FL], knots: 2.5, duration: [0.1, 0.3]}",
       "t.yaml:12: schedule[1].knots: expected an integer, got '2.5'"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [0, 0.3]}",
       "t.yaml:12: schedule[1].duration: minimum must be > 0, got 0"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [-0.1, 0.3]}",
       "t.yaml:12: schedule[1].duration: minimum must be > 0, got -0.1"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [0.4, 0.3]}",
       "t.yaml:12: schedule[1].duration: minimum 0.4 exceeds maximum 0.3"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [0.1, 0.3], initial: 0.5}",
       "t.yaml:12: schedule[1].initial: must be in [0.1, 0.3], got 0.5"},
      {12, "  - {name: left, feet: [FL, X], knots: 5, duration: [0.1, 0.3]}",
       "t.yaml:12: schedule[1].feet[1]: 'X' is not one of the task's feet"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [0.1, 0.3], knot: 3}",
       "t.yaml:12: schedule[1].knot: unknown key (expected one of: name, feet, knots, duration, "
       "initial)"},
      {12, "  - {name: left, feet: [FL], duration: [0.1, 0.3]}",
       "t.yaml:12: schedule[1]: missing required key 'knots'"},
      {12, "  - {name: left, feet: [FL], knots: 5, duration: [0.1, 0.2, 0.3]}",
       "t.yaml:12: schedule[1].duration: expected 2 numbers [min, max], got 3 number(s)"},
      {13, "  - {name: flight, feet: [FR], knots: 8, duration: [0.1, 0.5]}",
       "t.yaml:13: schedule[2].feet: the last phase must be a flight phase (no feet)"},
      {14, "total_time: [0.3, 0.35]",
       "t.yaml:14: total_time: maximum 0.35 is below the sum of the phase minima 0.4"},
      {14, "total_time: [1.5, 2.0]",
       "t.yaml:14: total_time: minimum 1.5 is above the sum of the phase maxima 1.4"},
      {14, "total_time: [1.0, 0.9]",
       "t.yaml:14: total_time: must be [min, max] with 0 < min <= max <= 10, got [1, 0.9]"},
      {15, "friction: 0", "t.yaml:15: friction: must be > 0, got 0"},
      {15, "friction: high", "t.yaml:15: friction: expected a number, got 'high'"},
      {15, "friction: [0.5]", "t.yaml:15: friction: expected a number"},
      {15, "friction: .inf", "t.yaml:15: friction: expected a finite number, got .inf"},
      {15, "frictoin: 0.8",
       "t.yaml:15: frictoin: unknown key (expected one of: name, description, robot, feet, start, "
       "target, platforms, schedule, total_time, friction, normal_force, clearance, "
       "foot_workspaces, weights, taylor_exponential, full_body)"},
      {16, "normal_force: [100, 2]", "t.yaml:16: normal_force: minimum 100 exceeds maximum 2"},
      {9, "  - {name: step, center: [2, 0, 0.1], size: [1, 0, 0.2]}",
       "t.yaml:9: platforms[0].size: every extent must be > 0, got [1, 0, 0.2]"},
      {9, "  - {name: step, center: [2, 0], size: [1, 1, 0.2]}",
       "t.yaml:9: platforms[0].center: expected 3 numbers [x, y, z], got 2 number(s)"},
      {6, "  position: [0.5, 0, 0.3, 1]",
       "t.yaml:6: target.position: expected 3 numbers [x, y, z], got 4 number(s)"},
      {7, "  rotation_vector_deg: {z: 90}",
       "t.yaml:7: target.rotation_vector_deg: expected a list"},
      {17, "clearance: {body: 0.05, feet: 0.01}",
       "t.yaml:17: clearance.feet: unknown key (expected one of: body, foot)"},
      {22, "taylor_exponential: maybe",
       "t.yaml:22: taylor_exponential: expected true or false, got 'maybe'"},
      {26, "  weights: {configuration: 3, torque: 0.01, termnal: 30}",
       "t.yaml:26: full_body.weights.termnal: unknown key (expected one of: configuration, "
       "torque, terminal)"},
      {29, "  dt: 0.001", "t.yaml:29: full_body.dt: must be in [0.002, 0.05] s, got 0.001"},
      {29, "  dt: 0.06", "t.yaml:29: full_body.dt: must be in [0.002, 0.05] s, got 0.06"},
      {30, "  momentum_transcription: 1",
       "t.yaml:30: full_body.momentum_transcription: expected true or false, got '1'"},
      {31, "  rolling_contact: rolling",
       "t.yaml:31: full_body.rolling_contact: expected true or false, got 'rolling'"},
      {1, "name: [hop]", "t.yaml:1: name: expected a string"},
      {1, "name: ../../etc/hop",
       "t.yaml:1: name: '../../etc/hop' must be a plain file name (letters, digits, _ - ., not "
       "starting with '.', at most 100 characters)"},
      {2, "robot: spot", "t.yaml:2: robot: unknown robot 'spot' (known: a1)"},
      {3, "feet: [FL, XX]", "t.yaml:3: feet[1]: 'XX' is not a foot of the a1 (FR, FL, RR, RL)"},
      {12, "  - {name: both, feet: [FL], knots: 5, duration: [0.1, 0.3]}",
       "t.yaml:12: schedule[1].name: phase 'both' is named twice"},
      {12, "  - {name: left, feet: [FL], knots: 1000000, duration: [0.1, 0.3]}",
       "t.yaml:12: schedule[1].knots: must be in [1, 1000], got 1000000"},
      {14, "total_time: [0.5, 1e9]",
       "t.yaml:14: total_time: must be [min, max] with 0 < min <= max <= 10, got [0.5, 1e+09]"},
      {15, "friction: 0.8\nfriction: 0.3", "t.yaml:16: friction: key given twice"},
      {24, "  pre_landing_knots: 100000",
       "t.yaml:24: full_body.pre_landing_knots: must be below the plan's knot intervals (at most "
       "280 at the longest phases), got 100000"},
      {25, "  final_joint_angles: [0.1, 0.2, 0.3]",
       "t.yaml:25: full_body.final_joint_angles: needs 12 entries (the a1's joints), got 3"},
      {4,
       "start: {position: [0, 0, 0.3], rotation_vector: [0, 0, 0], rotation_vector_deg: [0, "
       "0, 0]}",
       "t.yaml:4: start.rotation_vector_deg: give rotation_vector or rotation_vector_deg, not "
       "both"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(ErrorOf(WithLine(c.line, c.text)), c.message) << "line " << c.line << ": " << c.text;
  }
}

TEST(JumpTaskLoaderTest, PhaseKnotStepsNameTheirPhases) {
  const JumpTask t = ParseJumpTask(WithLine(29, "  dt: 0.01\n  phase_dt: {left: 0.005}"), "t.yaml");
  ASSERT_EQ(t.full_body.phase_dt.size(), 1u);
  EXPECT_EQ(t.full_body.phase_dt[0].first, "left");
  EXPECT_EQ(FullBodyKnotSteps(t), (std::vector<double>{0.01, 0.005, 0.01}));
  EXPECT_EQ(FullBodyKnotSteps(ParseJumpTask(kValid, "t.yaml")),
            (std::vector<double>{0.005, 0.005, 0.005}));
  struct Case {
    const char* text;  // replaces line 29; phase_dt is then on line 30
    const char* message;
  };
  const Case cases[] = {
      {"  dt: 0.01\n  phase_dt: {right: 0.005}",
       "t.yaml:30: full_body.phase_dt.right: no schedule phase is named 'right'"},
      {"  dt: 0.01\n  phase_dt: {left: 0.001}",
       "t.yaml:30: full_body.phase_dt.left: must be in [0.002, 0.05] s, got 0.001"},
      {"  dt: 0.01\n  phase_dt: {left: fast}",
       "t.yaml:30: full_body.phase_dt.left: expected a number, got 'fast'"},
      {"  dt: 0.01\n  phase_dt: [0.005]",
       "t.yaml:30: full_body.phase_dt: expected a mapping of phase names to steps (s)"},
      // The plan's grid is the smallest step: 0.01 s is 2.5 steps of 0.004 s.
      {"  dt: 0.01\n  phase_dt: {left: 0.004}",
       "t.yaml:29: full_body.dt: knot step 0.01 s of phase 'both' is not a multiple of the "
       "smallest, 0.004 s"},
      {"  dt: 0.004\n  phase_dt: {left: 0.01}",
       "t.yaml:30: full_body.phase_dt.left: knot step 0.01 s of phase 'left' is not a multiple of "
       "the smallest, 0.004 s"},
  };
  for (const Case& c : cases) EXPECT_EQ(ErrorOf(WithLine(29, c.text)), c.message) << c.text;
  JumpTask twice = t;
  twice.full_body.phase_dt.push_back({"left", 0.01});
  const auto problem = FindJumpTaskProblem(twice);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->key, "full_body.phase_dt.left");
  EXPECT_EQ(problem->message, "given twice");
}

TEST(JumpTaskLoaderTest, MissingTopLevelKeyPointsAtTheDocument) {
  EXPECT_EQ(ErrorOf(WithLine(14, "")), "t.yaml:1: missing required key 'total_time'");
  EXPECT_EQ(ErrorOf(WithLine(6, "  rotation_vector: [0, 0, 1]")),
            "t.yaml:6: target: missing required key 'position'");
}

TEST(JumpTaskLoaderTest, SyntaxErrorNamesFileAndLine) {
  const std::string message = ErrorOf(WithLine(16, "normal_force: [2, 100"));
  EXPECT_EQ(message.rfind("t.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
  // The unclosed flow sequence is detected at or after the line where it opens.
  const int line = std::stoi(message.substr(7));
  EXPECT_GE(line, 16) << message;
  EXPECT_EQ(ErrorOf("name: a\n  bad: indentation\n").rfind("t.yaml:2: YAML syntax error", 0), 0u)
      << ErrorOf("name: a\n  bad: indentation\n");
}

TEST(JumpTaskLoaderTest, TopLevelMustBeAMapping) {
  EXPECT_EQ(ErrorOf("- a\n- b\n"), "t.yaml:1: expected a mapping of task keys at the top level");
  EXPECT_EQ(ErrorOf(""), "t.yaml:1: expected a mapping of task keys at the top level");
}

TEST(JumpTaskLoaderTest, GeometryProblemsPointAtThePose) {
  // The target COM inside the step (x in [1.5, 2.5], top at 0.2).
  EXPECT_EQ(ErrorOf(WithLine(6, "  position: [2, 0, 0.1]")),
            "t.yaml:6: target.position: is inside platform 'step'");
  // Landing with the right foot on the step's edge and the COM on the ground.
  const std::string straddle = ErrorOf(WithLine(6, "  position: [1.45, 0, 0.3]"));
  EXPECT_EQ(straddle.rfind("t.yaml:6: target.position: foot ", 0), 0u) << straddle;
  EXPECT_NE(straddle.find("is over platform 'step', not the ground"), std::string::npos)
      << straddle;
  // COM too high for the feet to reach the ground.
  const std::string high = ErrorOf(WithLine(4, "start: {position: [0, 0, 0.6]}"));
  EXPECT_EQ(high.rfind("t.yaml:4: start.position: foot FL cannot reach the ground", 0), 0u) << high;
}

TEST(JumpTaskLoaderTest, LoadJumpTaskReportsTheFilePath) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "caper_jump_task_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  {
    std::ofstream out(path);
    out << WithLine(11, "  - {name: both, feet: [FL, FR], knots: 0, duration: [0.2, 0.6]}");
  }
  try {
    LoadJumpTask(path);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), path + ":11: schedule[0].knots: must be in [1, 1000], got 0");
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(LoadJumpTask(path), std::invalid_argument);  // gone: cannot open
}

// Sizes are bounded before anything is allocated for them: a file over 1 MiB is not read, a list
// over 1000 items not converted.
TEST(JumpTaskLoaderTest, SizesAreBoundedBeforeAllocation) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "caper_task_size_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "huge.yaml").string();
  {
    std::ofstream out(path);
    out << kValid << "# " << std::string(kMaxTaskFileBytes, 'x') << "\n";
  }
  try {
    LoadJumpTask(path);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": the task file has ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("over the limit of 1048576"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
  std::string list = "  final_joint_angles: [0";
  for (int i = 0; i < kMaxListLength; ++i) list += ", 0";
  EXPECT_EQ(
      ErrorOf(WithLine(25, list + "]")),
      "t.yaml:25: full_body.final_joint_angles: a list of 1001 items, over the limit of 1000");
}

TEST(JumpTaskLoaderTest, LoadTaskTakesNamesOrPaths) {
  const JumpTask by_name = LoadTask("barrel_roll");
  EXPECT_EQ(by_name.name, "barrel_roll");
  EXPECT_EQ(LoadTask(BuiltinTaskPath("barrel_roll")).name, "barrel_roll");
  try {
    LoadTask("triple_axel");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'triple_axel'"), std::string::npos) << message;
    for (const std::string& name : BuiltinTaskNames()) {
      EXPECT_NE(message.find(name), std::string::npos) << name << " not in: " << message;
    }
  }
  EXPECT_THROW(BuiltinTaskPath("triple_axel"), std::invalid_argument);
}

TEST(JumpTaskValidatorTest, ValidateNamesTheSource) {
  JumpTask t = ParseJumpTask(kValid, "inline.yaml");
  ValidateJumpTask(t);
  t.phases[1].knots = 0;
  try {
    ValidateJumpTask(t);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "inline.yaml: schedule[1].knots: must be in [1, 1000], got 0");
  }
}

TEST(JumpTaskValidatorTest, TerrainHeightTakesTheHighestBox) {
  JumpTask t;
  t.platforms.push_back({"low", {0, 0, 0.1}, {2, 2, 0.2}});
  t.platforms.push_back({"high", {0.5, 0, 0.25}, {0.5, 0.5, 0.5}});
  EXPECT_DOUBLE_EQ(TerrainHeightAt(t, 0.5, 0.0), 0.5);
  EXPECT_EQ(SurfaceIndexAt(t, 0.5, 0.0), 1);
  EXPECT_DOUBLE_EQ(TerrainHeightAt(t, -0.5, 0.0), 0.2);
  EXPECT_EQ(SurfaceIndexAt(t, 3.0, 0.0), -1);
  EXPECT_DOUBLE_EQ(TerrainHeightAt(t, 3.0, 0.0), 0.0);
}

}  // namespace
}  // namespace caper::opt
