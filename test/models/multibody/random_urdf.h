#pragma once

// Test helper: URDF text for randomly generated kinematic trees (chains and branches, mixed
// revolute / continuous / prismatic / fixed joints, general axes and placements, random inertias).

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace caper::multibody::testing {

struct RandomTreeOptions {
  int links = 8;
  double branch_probability = 0.4;  ///< chance that a link hangs off a random earlier link
  bool allow_fixed = true;
  bool allow_prismatic = true;
};

inline std::string Origin(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::ostringstream os;
  os << "<origin xyz=\"" << scale * u(rng) << " " << scale * u(rng) << " " << scale * u(rng)
     << "\" rpy=\"" << 3 * u(rng) << " " << 1.5 * u(rng) << " " << 3 * u(rng) << "\"/>";
  return os.str();
}

inline std::string RandomInertial(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Principal moments satisfying the triangle inequality: from a random positive mass distribution.
  const double a = 0.05 + u(rng), b = 0.05 + u(rng), c = 0.05 + u(rng);
  const double mass = 0.5 + 2.0 * u(rng);
  std::ostringstream os;
  os << "<inertial>" << Origin(rng, 0.2) << "<mass value=\"" << mass << "\"/>"
     << "<inertia ixx=\"" << 0.1 * mass * (b + c) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
     << 0.1 * mass * (a + c) << "\" iyz=\"0\" izz=\"" << 0.1 * mass * (a + b) << "\"/></inertial>";
  return os.str();
}

inline std::string RandomTreeUrdf(unsigned seed, const RandomTreeOptions& options = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream os;
  os.precision(17);
  os << "<robot name=\"random\">\n<link name=\"link0\">" << RandomInertial(rng) << "</link>\n";
  for (int i = 1; i < options.links; ++i) {
    const int parent = u(rng) < options.branch_probability
                           ? std::uniform_int_distribution<int>(0, i - 1)(rng)
                           : i - 1;
    const double pick = u(rng);
    std::string type = "revolute";
    if (pick < 0.2 && options.allow_fixed) {
      type = "fixed";
    } else if (pick < 0.4 && options.allow_prismatic) {
      type = "prismatic";
    } else if (pick < 0.6) {
      type = "continuous";
    }
    os << "<link name=\"link" << i << "\">" << RandomInertial(rng) << "</link>\n";
    os << "<joint name=\"joint" << i << "\" type=\"" << type << "\"><parent link=\"link" << parent
       << "\"/><child link=\"link" << i << "\"/>" << Origin(rng, 0.5);
    if (type != "fixed") {
      std::normal_distribution<double> n(0.0, 1.0);
      if (u(rng) < 0.5) {
        const int k = std::uniform_int_distribution<int>(0, 2)(rng);
        os << "<axis xyz=\"" << (k == 0) << " " << (k == 1) << " " << (k == 2) << "\"/>";
      } else {
        os << "<axis xyz=\"" << n(rng) << " " << n(rng) << " " << n(rng) << "\"/>";
      }
    }
    if (type == "revolute" || type == "prismatic") {
      os << "<limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"5\"/>";
    }
    os << "<dynamics damping=\"0.1\" friction=\"0.2\"/></joint>\n";
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace caper::multibody::testing
