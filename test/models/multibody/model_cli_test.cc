// `caper model`: runs the built binary on good and bad inputs.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string TempDir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("caper_model_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

Result RunCli(const std::string& args) {
  const std::string dir = TempDir();
  const std::string command =
      std::string(CAPER_CLI) + " model " + args + " > " + dir + "/out.txt 2> " + dir + "/err.txt";
  const int status = std::system(command.c_str());
  Result result;
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadAll(dir + "/out.txt");
  result.err = ReadAll(dir + "/err.txt");
  return result;
}

std::string WriteUrdf(const std::string& name, const std::string& xml) {
  const std::string path = TempDir() + "/" + name;
  std::ofstream(path) << xml;
  return path;
}

std::string OneLink(const std::string& inertial, const std::string& type = "continuous") {
  return "<robot name=\"r\"><link name=\"base\"/><link name=\"l\">" + inertial +
         "</link><joint name=\"j\" type=\"" + type +
         "\"><parent link=\"base\"/><child link=\"l\"/></joint></robot>";
}

void ExpectBadInput(const std::string& args, const std::string& expected_error) {
  const Result result = RunCli(args);
  EXPECT_EQ(result.code, 2) << args;
  EXPECT_EQ(result.err, "caper model: " + expected_error + "\n") << args;
  EXPECT_TRUE(result.out.empty());
}

Eigen::MatrixXd Matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) m(r, c) = rows[r][c];
  }
  return m;
}

Eigen::VectorXd Vector(const nlohmann::json& values) {
  Eigen::VectorXd x(values.size());
  for (int k = 0; k < x.size(); ++k) x[k] = values[k];
  return x;
}

TEST(ModelCli, A1AtAGivenState) {
  std::ostringstream q, v, tau;
  q << "0.1,0.2,0.3,0.0,0.0,0.38941834,0.92106099";  // yaw 0.8 rad
  for (int k = 0; k < 12; ++k) q << "," << 0.1 * (k % 3) - 0.05;
  for (int k = 0; k < 18; ++k) v << (k ? "," : "") << 0.1 * k - 0.5;
  for (int k = 0; k < 18; ++k) tau << (k ? "," : "") << (k < 6 ? 0.0 : 1.0 + k);
  const Result result = RunCli(testing::A1Path() + " --json --q " + q.str() + " --v " + v.str() +
                               " --tau " + tau.str());
  ASSERT_EQ(result.code, 0) << result.err;
  const nlohmann::json out = nlohmann::json::parse(result.out);
  EXPECT_EQ(out["nq"], 19);
  EXPECT_EQ(out["nv"], 18);
  ASSERT_EQ(out["joint_names"].size(), 12u);
  EXPECT_EQ(out["joint_names"][0], "FR_hip_joint");
  const Eigen::MatrixXd m = Matrix(out["mass_matrix"]);
  EXPECT_LT((m - m.transpose()).norm(), 1e-12);
  EXPECT_NEAR(m(0, 0), out["total_mass"].get<double>(), 1e-12);  // base linear block = m 1
  // M qdd + bias = tau.
  Eigen::VectorXd tau_vector(18);
  for (int k = 0; k < 18; ++k) tau_vector[k] = k < 6 ? 0.0 : 1.0 + k;
  EXPECT_LT((m * Vector(out["aba"]) + Vector(out["bias"]) - tau_vector).norm(), 1e-8);
  // Base frame at the given position.
  EXPECT_NEAR(out["frames"]["trunk"][2].get<double>(), 0.3, 1e-12);
  EXPECT_TRUE(out["frames"].contains("FR_foot"));
  EXPECT_EQ(out["com"].size(), 3u);
}

TEST(ModelCli, DefaultsAndFixedBase) {
  const Result result = RunCli(testing::A1Path() + " --json --fixed-base");
  ASSERT_EQ(result.code, 0) << result.err;
  const nlohmann::json out = nlohmann::json::parse(result.out);
  EXPECT_EQ(out["nq"], 12);
  EXPECT_EQ(out["nv"], 12);
  // v = 0: bias = gravity; tau = 0: M aba = -g.
  EXPECT_LT((Vector(out["bias"]) - Vector(out["gravity"])).norm(), 1e-12);
  EXPECT_LT((Matrix(out["mass_matrix"]) * Vector(out["aba"]) + Vector(out["gravity"])).norm(),
            1e-9);
}

TEST(ModelCli, MissingFile) {
  ExpectBadInput("/nonexistent/a.urdf --json", "/nonexistent/a.urdf: cannot open file");
}

TEST(ModelCli, MalformedXml) {
  const std::string path =
      WriteUrdf("malformed.urdf", "<robot name=\"r\">\n<link name=\"a\">\n</robot>");
  ExpectBadInput(path,
                 path + ": malformed XML at line 3: closing tag </robot> does not match <link>");
}

TEST(ModelCli, NoInertialOnMovingLink) {
  const std::string path = WriteUrdf("no_inertial.urdf", OneLink(""));
  ExpectBadInput(path + " --fixed-base", path + ": link 'l': no inertial on a moving link");
}

TEST(ModelCli, ZeroAndNegativeMass) {
  const std::string inertia =
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>";
  const std::string zero = WriteUrdf(
      "zero_mass.urdf", OneLink("<inertial><mass value=\"0\"/>" + inertia + "</inertial>"));
  ExpectBadInput(zero + " --fixed-base", zero + ": link 'l': mass must be positive, got 0");
  const std::string negative = WriteUrdf(
      "negative_mass.urdf", OneLink("<inertial><mass value=\"-1.5\"/>" + inertia + "</inertial>"));
  ExpectBadInput(negative + " --fixed-base",
                 negative + ": link 'l': mass must be positive, got -1.5");
}

TEST(ModelCli, InertiaNotPositiveDefinite) {
  const std::string path = WriteUrdf(
      "bad_inertia.urdf", OneLink("<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" "
                                  "ixz=\"0\" iyy=\"-1\" iyz=\"0\" izz=\"1\"/></inertial>"));
  ExpectBadInput(path + " --fixed-base", path + ": link 'l': inertia is not positive definite");
}

TEST(ModelCli, UnknownJointType) {
  const std::string path = WriteUrdf(
      "bad_joint.urdf", OneLink("<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" "
                                "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
                                "screw"));
  ExpectBadInput(path, path + ": joint 'j': unknown joint type 'screw'");
}

TEST(ModelCli, VectorOfTheWrongLength) {
  ExpectBadInput(testing::A1Path() + " --q 1,2,3", "--q: expected 19 values, got 3");
  ExpectBadInput(testing::A1Path() + " --v 0", "--v: expected 18 values, got 1");
  ExpectBadInput(testing::A1Path() + " --fixed-base --tau 1,2", "--tau: expected 12 values, got 2");
  ExpectBadInput(testing::A1Path() + " --v 1,x", "--v: 'x' is not a number");
  ExpectBadInput(testing::A1Path() + " --q 1e308,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0",
                 "--q: '1e308' is beyond ±1e6");
}

TEST(ModelCli, QuaternionFarFromUnitNorm) {
  ExpectBadInput(testing::A1Path() + " --q 0,0,0,0,0,0,2,0,0,0,0,0,0,0,0,0,0,0,0",
                 "--q: base quaternion norm 2 is not 1");
}

}  // namespace
}  // namespace caper::multibody
