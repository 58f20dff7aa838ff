#pragma once

// Building a Model from a URDF (urdfdom for the semantics, a small XML scanner for the element
// order).
//
// - Joint types: revolute, continuous, prismatic, fixed. floating/planar and unknown types throw.
// - Fixed joints are merged: the child link's inertia is added to the parent body (expressed in the
//   body frame) and the link stays a Frame. Every URDF link is a frame.
// - Body order: depth-first from the root link, children in the order their <joint> elements appear
//   in the XML (urdfdom keeps them alphabetically, so the order is read from the XML text by a
//   small scanner in urdf_parser.cc that also checks the tags nest and reports the line of a
//   fault).
// - Floating base (default): the root link gets a free joint named options.root_joint_name.
//   Fixed base: the root link (and links fixed to it) is welded to the world.
// - Collision spheres and boxes are kept (placement in the body frame); other shapes are skipped.
// - Joint limits (<limit>) and <dynamics damping friction> are kept in the model; the dynamics
//   algorithms do not use them.
//
// Errors (std::runtime_error, one line starting with the source name, i.e. the file path or
// options.source_name for strings): unreadable file, malformed XML (with the line), invalid URDF
// (urdfdom's reason), an unknown or unsupported joint type, a moving body with no mass (no
// inertial on it or on links fixed to it), a mass <= 0 or over kMaxLinkMass, an inertia that is
// not positive definite or whose principal moments break the triangle inequality, a joint whose
// lower limit is above its upper one, a zero joint axis, a link that is the child of two joints
// (a loop), and inputs over the size limits below (checked before the XML is parsed).

#include <cstdint>
#include <string>

#include "models/multibody/model.h"

namespace caper::multibody {

/// Limits no robot file comes near: its size, how deep its elements nest, a link's mass.
inline constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;
inline constexpr std::size_t kMaxXmlDepth = 100;
inline constexpr double kMaxLinkMass = 1e6;  // kg

struct UrdfOptions {
  bool floating_base = true;
  std::string root_joint_name = "root_joint";
  /// Name used in error messages by ModelFromUrdfString.
  std::string source_name = "<urdf string>";
};

Model ModelFromUrdfFile(const std::string& path, const UrdfOptions& options = {});
Model ModelFromUrdfString(const std::string& xml, const UrdfOptions& options = {});

}  // namespace caper::multibody
