// `caper robust`: the perturbation file, the trials' draws, the statistics, and the command on
// the CI hop (planned once, 8 trials on one thread and on two: the same robust.json).

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/robust/perturbations.h"
#include "apps/robust/robust_run.h"
#include "apps/robust/robust_trial.h"
#include "test/support/cli_runner.h"

namespace caper::robust {
namespace {

namespace fs = std::filesystem;
using caper::testing::CliResult;
using caper::testing::RunCaper;
using ::testing::HasSubstr;

TEST(Perturbations, AFileChangesWhatItSaysAndKeepsTheRest) {
  const PerturbationRanges p = ParsePerturbations(
      "friction: {landing: [0.2, 0.3]}\nlatency: false\nsensing: {joint_velocity: 0.2}\n", "p");
  EXPECT_TRUE(p.friction);
  EXPECT_EQ(p.landing_friction.lo, 0.2);
  EXPECT_EQ(p.landing_friction.hi, 0.3);
  EXPECT_EQ(p.takeoff_friction.lo, 0.4);  // the default
  EXPECT_FALSE(p.latency);
  EXPECT_EQ(p.joint_velocity_sigma, 0.2);
  EXPECT_EQ(p.joint_position_sigma, 0.005);
  EXPECT_TRUE(p.payload);
  const PerturbationRanges defaults = ParsePerturbations("", "empty");
  EXPECT_TRUE(defaults.sensing && defaults.initial_pose && defaults.landing_height);
}

TEST(Perturbations, BadFilesNameTheFileLineAndKey) {
  const auto message = [](const std::string& yaml) {
    try {
      ParsePerturbations(yaml, "bad.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("friction: true\nwind: 3\n"),
            "bad.yaml:2: wind: unknown key (expected one of: friction, payload, motor_strength, "
            "latency, sensing, landing_height, initial_pose)");
  EXPECT_EQ(message("payload: {mass_fraction: [0.2, 0.1]}\n"),
            "bad.yaml:1: payload.mass_fraction: lo must not exceed hi");
  EXPECT_EQ(message("sensing: {joint_position: -1}\n"),
            "bad.yaml:1: sensing.joint_position: must be >= 0, not -1");
  EXPECT_EQ(message("friction: {takeoff: [0, 1]}\n"),
            "bad.yaml:1: friction.takeoff: friction must be > 0");
  EXPECT_EQ(message("latency: true\nlatency: false\n"), "bad.yaml:2: latency: given twice");
  EXPECT_EQ(message("motor_strength: {torque_scale: [0.9]}\n"),
            "bad.yaml:1: motor_strength.torque_scale: expected [lo, hi]");
  EXPECT_EQ(message("landing_height: maybe\n"),
            "bad.yaml:1: landing_height: expected true, false or a mapping of settings");
  EXPECT_THAT(message("friction: [\n"), HasSubstr("bad.yaml:"));
  EXPECT_THAT([] { LoadPerturbations("/nonexistent/p.yaml"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "/nonexistent/p.yaml: cannot open the perturbation file"));
}

TEST(RobustStatistics, WilsonIntervalAndSpread) {
  const auto [lo0, hi0] = WilsonInterval(0, 8);
  EXPECT_DOUBLE_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.3244, 1e-4);
  const auto [lo8, hi8] = WilsonInterval(8, 8);
  EXPECT_NEAR(lo8, 0.6756, 1e-4);
  EXPECT_DOUBLE_EQ(hi8, 1.0);
  const auto [lo5, hi5] = WilsonInterval(5, 10);
  EXPECT_NEAR(lo5, 0.2366, 1e-4);
  EXPECT_NEAR(hi5, 0.7634, 1e-4);
  const Spread s = SpreadOf({10, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.p90, 9.1);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
}

TEST(RobustTrial, DrawsDependOnTheSeedAndIndexAloneAndStayInTheirRanges) {
  const PerturbationRanges ranges;
  const TrialDraw a = DrawTrial(ranges, 5, 3, 12, 0.6, 12.45, 1e-4);
  const TrialDraw b = DrawTrial(ranges, 5, 3, 12, 0.6, 12.45, 1e-4);
  EXPECT_EQ(TrialDrawValues(a), TrialDrawValues(b));
  EXPECT_NE(TrialDrawValues(a), TrialDrawValues(DrawTrial(ranges, 5, 4, 12, 0.6, 12.45, 1e-4)));
  EXPECT_NE(TrialDrawValues(a), TrialDrawValues(DrawTrial(ranges, 6, 3, 12, 0.6, 12.45, 1e-4)));
  EXPECT_EQ(TrialDrawValues(a).size(), TrialDrawColumns(12).size());
  for (int i = 0; i < 200; ++i) {
    const TrialDraw d = DrawTrial(ranges, 1, i, 12, 0.6, 12.45, 1e-4);
    EXPECT_GE(d.takeoff_friction, 0.4);
    EXPECT_LE(d.landing_friction, 1.0);
    EXPECT_LE(d.payload_mass_kg, 0.15 * 12.45);
    EXPECT_LE(d.payload_offset_m.cwiseAbs().maxCoeff(), 0.03);
    EXPECT_LE((d.torque_scale.array() - 1.0).abs().maxCoeff(), 0.1);
    EXPECT_GE(d.latency_steps, 0);
    EXPECT_LE(d.latency_steps, 20);
    EXPECT_DOUBLE_EQ(d.latency_s, d.latency_steps * 1e-4);
    EXPECT_LE(std::abs(d.landing_height_m), 0.02);
    EXPECT_LE(d.initial_offset_m.norm(), 0.01);
    EXPECT_LE(std::abs(d.initial_heading_deg), 2.0);
  }
  // Switched off, a perturbation takes its nominal value; the other draws stay as they were.
  PerturbationRanges no_friction;
  no_friction.friction = false;
  const TrialDraw c = DrawTrial(no_friction, 5, 3, 12, 0.6, 12.45, 1e-4);
  EXPECT_EQ(c.takeoff_friction, 0.6);
  EXPECT_EQ(c.landing_friction, 0.6);
  EXPECT_EQ(c.payload_mass_kg, a.payload_mass_kg);
  EXPECT_EQ(c.torque_scale, a.torque_scale);
  EXPECT_EQ(c.noise_seed, a.noise_seed);
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(RobustCommand, TheCiHopTheSameOnOneThreadAndTwoAndASlipperyWorldFails) {
  const fs::path dir = caper::testing::FreshTempDir("robust");
  const std::string hop = (fs::path(CAPER_SOURCE_DIR) / "test/data/forward_hop.yaml").string();
  const std::string base = "robust " + hop + " --seed 11 --out " + dir.string();
  const CliResult one = RunCaper(base + " --trials 8 --jobs 1");
  ASSERT_EQ(one.code, 0) << one.err;
  const nlohmann::json first = ReadJson(dir / "robust.json");
  const std::string first_csv = caper::testing::ReadFileText(dir / "trials.csv");
  const CliResult two = RunCaper(base + " --trials 8 --jobs 2 --json");
  ASSERT_EQ(two.code, 0) << two.err;
  const nlohmann::json second = ReadJson(dir / "robust.json");
  EXPECT_EQ(first, second);
  EXPECT_EQ(nlohmann::json::parse(two.out), second);  // --json prints robust.json
  EXPECT_EQ(caper::testing::ReadFileText(dir / "trials.csv"), first_csv);

  EXPECT_EQ(first["task"], "forward_hop");
  EXPECT_EQ(first["trials"], 8);
  EXPECT_EQ(first["seed"], 11);
  const int successes = first["successes"];
  EXPECT_DOUBLE_EQ(first["success_rate"].get<double>(), successes / 8.0);
  const auto [lo, hi] = WilsonInterval(successes, 8);
  EXPECT_DOUBLE_EQ(first["success_rate_ci95"][0].get<double>(), lo);
  EXPECT_DOUBLE_EQ(first["success_rate_ci95"][1].get<double>(), hi);
  int failures = 0;
  for (const auto& [reason, count] : first["failures"].items()) failures += count.get<int>();
  EXPECT_EQ(failures, 8 - successes);
  for (const char* key : {"final_position_error_m", "max_tilt_after_landing_deg"}) {
    const nlohmann::json& s = first[key];
    EXPECT_LE(s["median"].get<double>(), s["p90"].get<double>()) << key;
    EXPECT_LE(s["p90"].get<double>(), s["max"].get<double>()) << key;
  }
  EXPECT_TRUE(first["perturbations"]["friction"]["on"].get<bool>());
  EXPECT_TRUE(first["worst_trial_reproduced"].get<bool>());
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "worst" / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "plan" / "joint_plan.json"));
  // trials.csv: a header and one row per trial.
  EXPECT_EQ(std::count(first_csv.begin(), first_csv.end(), '\n'), 9);

  // The ground as slippery as ice: every trial fails, with its reason.
  const fs::path slip = dir / "slip.yaml";
  std::ofstream(slip) << "friction: {takeoff: [0.05, 0.05], landing: [0.05, 0.05]}\n";
  const CliResult slippery =
      RunCaper(base + " --trials 4 --perturbations " + slip.string() + " --json");
  ASSERT_EQ(slippery.code, 0) << slippery.err;
  const nlohmann::json s = nlohmann::json::parse(slippery.out);
  EXPECT_EQ(s["successes"], 0);
  int counted = 0;
  for (const auto& [reason, count] : s["failures"].items()) {
    EXPECT_THAT(reason, ::testing::AnyOf("body_contact", "tilt", "position_error",
                                         "heading_error", "no_touchdown"));
    counted += count.get<int>();
  }
  EXPECT_EQ(counted, 4);
  fs::remove_all(dir);
}

TEST(RobustCommand, BadInputExitsTwoWithOneLine) {
  const fs::path dir = caper::testing::FreshTempDir("robust_bad");
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "payload: {mass_fraction: [0.3, 0.1]}\n";
  CliResult r = RunCaper("robust lateral_jump --perturbations " + bad.string() + " --out " +
                         dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "caper robust: " + bad.string() +
                       ":1: payload.mass_fraction: lo must not exceed hi\n");
  r = RunCaper("robust lateral_jump --trials 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--trials"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = RunCaper("robust no_such_task");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("no_such_task"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace caper::robust
