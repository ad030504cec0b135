// From a chain as a file writes it (fixed joints, inertial frames, a payload) to the model's
// chain of moving joints, each carrying one rigid link. Both readers (YAML and URDF) describe the
// file this way and share this assembly, so `dyngen convert` (URDF -> YAML) yields a file whose
// model is identical, expression for expression.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/input_error.hpp"
#include "model/robot_model.hpp"

namespace dyngen::model {

/// Mass properties as a URDF <inertial> gives them: the inertial frame (origin at the centre of
/// mass, axes those of the tensor) in the link frame, and the inertia about the centre of mass
/// in that frame.
struct InertialDescription {
  GiNaC::ex mass = 0;
  OriginXyzRpy frame;
  ExMat3 inertia{};
  /// False where the file says physical_consistency: false (a published set kept as written):
  /// neither this body nor a link it is merged into is checked.
  bool consistency_checked = true;
  /// Set when the body is not physical and kept as written all the same (the banner says so).
  bool accepted_unphysical = false;
  SourceLocation location;  ///< of the body's description, for messages
  std::string path;         ///< joints[2].link, link[panda_link3]
};

/// A coupling as written (robot.yaml `coupling:`, URDF <mimic>): q = sum coefficient * q_element
/// + offset over elements of RobotDescription::joints, which may be coupled themselves.
struct CouplingDescription {
  std::vector<std::pair<int, GiNaC::ex>> terms;  ///< (element index, exact coefficient)
  GiNaC::ex offset = 0;
  SourceLocation location;
  std::string path;  ///< for messages: joints[2].coupling, joint[gripper_r_joint_m].mimic
};

/// One joint as written, before fixed joints are merged away.
struct ChainJoint {
  Joint joint;         ///< kind, frame, motor, friction, limits, location; `joint.link` unused
  bool fixed = false;  ///< rigid: its transform and body join the link of its parent
  /// The element (index in RobotDescription::joints, smaller than this one's) whose link carries
  /// this joint, kBaseLink, or kPreviousJoint (the element before it: a serial chain).
  int parent = kPreviousJoint;
  std::optional<InertialDescription> body;  ///< the link after the joint; none: massless
  /// Set when the file gives the moving link no mass properties at all (URDF without
  /// <inertial>): the model is kinematics-only.
  std::optional<MissingInertial> missing_inertial;
  /// Set for a dependent joint (model::JointCoupling after assembly).
  std::optional<CouplingDescription> coupling;
  std::string path;  ///< for messages: joints[3], joint[panda_joint4]
};

/// A named frame as written: fixed in the link after element `parent` (or in the base), at
/// `origin` from that link's frame.
struct FrameDescription {
  std::string name;
  int parent = kBaseLink;  ///< index in RobotDescription::joints, or kBaseLink
  OriginXyzRpy origin;
  SourceLocation location;
  std::string path;  ///< for messages: frames[2], link[panda_hand]
};

/// A loop closure as written: frames and joints by name (resolved on assembly).
struct LoopDescription {
  std::string name;
  std::string frame_a, frame_b;
  LoopConstraint constraint = LoopConstraint::kPoint;
  int normal_axis = 2;
  SourceLocation location;
  std::string path;  ///< for messages: loops[0]
};

struct RobotDescription {
  std::string name;
  std::string source_file;
  std::string source_sha256;
  ExVec3 gravity{0, 0, 0};           ///< in the world frame
  std::optional<OriginXyzRpy> base;  ///< world <- base; none: they coincide
  std::vector<ChainJoint> joints;    ///< every parent before its children
  std::vector<FrameDescription> frames;
  std::vector<LoopDescription> loops;
  /// The actuated joints by name (robot.yaml `actuated:`), with where the list is written.
  std::vector<std::string> actuated;
  SourceLocation actuated_location;
  std::optional<OriginXyzRpy> tool;            ///< after the last joint (fixed ones included)
  std::optional<InertialDescription> payload;  ///< a rigid body in the tool frame
  std::vector<LengthParameter> lengths;
  std::vector<InputWarning> warnings;  ///< in file order, for the command line to print
  /// The file's rotor_model (robot.yaml; a URDF's transmissions are full rotors): the default of
  /// an overlay's motors.
  RotorModel rotor_model = RotorModel::kFull;
  /// How the file keeps a body that is not physical, for messages.
  std::string unphysical_opt_out = "physical_consistency: false";
};

/// The model: each fixed joint's transform is composed into the placements of the moving joints
/// it carries (and of the frames and the tool after it), and the body it carries is combined
/// exactly (parallel axes) with the moving link it is fixed to; bodies fixed to the base do not
/// move. Each moving joint's parent becomes the moving joint whose link carries it. The tool
/// (and payload) belong to the link of the last moving joint. Throws InputError when there is no
/// moving joint, a parent index is not smaller than its child's, the tool follows a fixed joint
/// on another branch, or a joint moves neither mass nor inertia (its row of B(q) would vanish;
/// not checked for a kinematics-only model, whose dynamics cannot be generated anyway); and, for
/// couplings, as resolve_couplings() (model/joint_couplings.hpp).
RobotModel assemble_robot(const RobotDescription& description);

/// Throws InputError at the first link without mass properties, if any, saying that `needed_by`
/// (e.g. "mass_matrix") needs them and which functions can be generated without them.
void require_mass_properties(const RobotModel& robot, const std::string& needed_by);

/// `inertial` about its centre of mass with the axes of the frame it is described in.
LinkInertial in_parent_frame(const InertialDescription& inertial);

}  // namespace dyngen::model
