// The immutable description of a serial robot: joints, one primary kinematic description (D-H table,
// elementary transforms or screw axes) with the other forms derived from it, base and tool.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dh_table.hpp"
#include "elementary_transform.hpp"
#include "joint.hpp"
#include "kinematic_chain.hpp"
#include "link_visual.hpp"
#include "name_table.hpp"
#include "screw_model.hpp"

namespace kinelab {

enum class DescriptionKind { DenavitHartenberg, ElementaryTransforms, Screws };

/// A robot that cannot be built, with the part at fault when there is one (the app marks that row).
class RobotError : public std::invalid_argument {
 public:
  enum class Part { Robot, Joint, DhRow, Transform };
  RobotError(const std::string& message, Part part, int index)
      : std::invalid_argument(message), part_(part), index_(index) {}
  Part part() const { return part_; }
  int index() const { return index_; }  ///< 0-based: the joint, the D-H row or the elementary transform

 private:
  Part part_;
  int index_;
};

inline constexpr NameTable<DescriptionKind, 3> kDescriptionKindNames{{{{DescriptionKind::DenavitHartenberg, "dh"},
                                                                       {DescriptionKind::ElementaryTransforms, "ets"},
                                                                       {DescriptionKind::Screws, "screws"}}}};
inline const char* descriptionKindName(DescriptionKind kind) { return kDescriptionKindNames.name(kind); }

/// A robot. Build it with one of the factories; they validate everything and throw
/// std::invalid_argument naming the field at fault (sizes, NaN, reversed limits, improper rotations,
/// zero joints). Frames: `base` maps frame 0 into the fixed base frame in which every pose and
/// Jacobian is expressed; `tool` maps the flange (last link frame) to the tool frame.
class Robot {
 public:
  struct Info {
    std::string name;
    std::string source;  ///< where the numbers come from
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    std::vector<LinkVisual> visuals;  ///< meshes per link, for drawing (none: procedural bodies)
  };

  static Robot fromDh(Info info, std::vector<Joint> joints, DhTable table);
  /// `ets` is the chain from frame 0 to the flange; its joint factors name joints by index, each
  /// joint exactly once, in order.
  static Robot fromEts(Info info, std::vector<Joint> joints, ElementaryTransformSequence ets);
  static Robot fromScrews(Info info, std::vector<Joint> joints, ScrewModel screws);

  const std::string& name() const { return info_.name; }
  const std::string& source() const { return info_.source; }
  const Eigen::Isometry3d& base() const { return info_.base; }
  const Eigen::Isometry3d& tool() const { return info_.tool; }
  const std::vector<LinkVisual>& visuals() const { return info_.visuals; }
  const std::vector<Joint>& joints() const { return joints_; }
  int dof() const { return static_cast<int>(joints_.size()); }

  DescriptionKind primary() const { return primary_; }
  /// The D-H table, for robots described by one (there is no general conversion into D-H).
  const std::optional<DhTable>& dh() const { return dh_; }
  const ElementaryTransformSequence& ets() const { return ets_; }
  const ScrewModel& screws() const { return screws_; }
  /// The compiled chain used by the fast algorithms.
  const std::vector<ChainLink>& links() const { return links_; }
  /// The same chain with base and tool folded in, for the hot loops.
  const FoldedChain& folded() const { return folded_; }

  std::vector<std::string> jointNames() const;
  /// Centre of each joint's range (rad or m), a safe default configuration.
  Eigen::VectorXd midConfiguration() const;
  /// Throws std::invalid_argument unless q has dof() finite entries.
  void checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  Robot(Info info, std::vector<Joint> joints, DescriptionKind primary);
  void deriveScrewsFromLinks();
  Robot&& finish();

  Info info_;
  std::vector<Joint> joints_;
  DescriptionKind primary_;
  std::optional<DhTable> dh_;
  ElementaryTransformSequence ets_;
  ScrewModel screws_;
  std::vector<ChainLink> links_;
  FoldedChain folded_;
};

}  // namespace kinelab
