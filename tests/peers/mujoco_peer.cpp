// MuJoCo as a peer: its URDF importer compiles the same file (patched in memory, see
// mujoco_urdf), then the smooth-dynamics stages are called one by one so that nothing but the
// quantity asked for (no constraints, no passive forces) enters.
#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "peer.hpp"
#include "peer_objects.hpp"

namespace peers {

namespace {

Eigen::Vector3d vector_attribute(const tinyxml2::XMLElement* element, const char* name) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const char* text = element ? element->Attribute(name) : nullptr;
  if (text) std::istringstream(text) >> v[0] >> v[1] >> v[2];
  return v;
}

double double_attribute(const tinyxml2::XMLElement* element, const char* name) {
  return element ? element->DoubleAttribute(name) : 0.0;
}

const tinyxml2::XMLElement* parent_joint(const tinyxml2::XMLElement* robot,
                                         const std::string& link) {
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* child = joint->FirstChildElement("child");
    if (child && child->Attribute("link", link.c_str())) return joint;
  }
  return nullptr;
}

/// A URDF <inertial> with the inertia tensor about the COM in link-frame axes (URDF gives it in
/// the inertial frame, rotated by the origin's rpy: R I R^T).
struct Inertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

Inertial read_inertial(const tinyxml2::XMLElement* inertial) {
  const tinyxml2::XMLElement* origin = inertial->FirstChildElement("origin");
  const tinyxml2::XMLElement* inertia = inertial->FirstChildElement("inertia");
  const auto at = [inertia](const char* name) { return double_attribute(inertia, name); };
  Eigen::Matrix3d i_inertial;
  i_inertial << at("ixx"), at("ixy"), at("ixz"), at("ixy"), at("iyy"), at("iyz"), at("ixz"),
      at("iyz"), at("izz");
  const Eigen::Vector3d rpy = vector_attribute(origin, "rpy");
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return {double_attribute(inertial->FirstChildElement("mass"), "value"),
          vector_attribute(origin, "xyz"), r * i_inertial * r.transpose()};
}

/// MuJoCo's compiler rejects a moving body whose mass or principal moments are below mjMINVAL,
/// or whose moments break the triangle inequality A + B >= C (balanceinertia would "fix" that
/// by changing the moment that matters, so it is no option). The PUMA's link 1 is such a body:
/// mass 0, inertia diag(0, 0, 0.35). A link hinged to the root with its COM on the joint axis
/// only ever turns about that base-fixed axis, so nothing but its moment about the axis, a^T I a,
/// enters a joint torque, B, g, J or the pose: such a link gets 1 kg and the isotropic inertia
/// (a^T I a) * 1, which MuJoCo accepts and which leaves every compared quantity unchanged. Any
/// other rejected link is left alone (MuJoCo then reports it).
void make_unobservable_inertia_valid(tinyxml2::XMLElement* robot, const std::string& root) {
  for (tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    tinyxml2::XMLElement* element = link->FirstChildElement("inertial");
    if (!element) continue;
    const Inertial inertial = read_inertial(element);
    const Eigen::Vector3d moments =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertial.inertia).eigenvalues();
    if (inertial.mass >= mjMINVAL && moments[0] >= mjMINVAL &&
        moments[0] + moments[1] >= moments[2])  // ascending
      continue;

    const tinyxml2::XMLElement* joint = parent_joint(robot, link->Attribute("name"));
    const tinyxml2::XMLElement* parent = joint ? joint->FirstChildElement("parent") : nullptr;
    const bool hinged_to_root =
        parent && parent->Attribute("link", root.c_str()) &&
        (joint->Attribute("type", "revolute") || joint->Attribute("type", "continuous"));
    if (!hinged_to_root) continue;
    const Eigen::Vector3d axis = vector_attribute(joint->FirstChildElement("axis"), "xyz");
    if (inertial.com.cross(axis).norm() > 1e-15) continue;
    const double moment = axis.dot(inertial.inertia * axis);

    element->FirstChildElement("mass")->SetAttribute("value", 1.0);
    tinyxml2::XMLElement* inertia = element->FirstChildElement("inertia");
    for (const char* name : {"ixx", "iyy", "izz"}) inertia->SetAttribute(name, moment);
    for (const char* name : {"ixy", "ixz", "iyz"}) inertia->SetAttribute(name, 0.0);
  }
}

/// The URDF as MuJoCo should read it, and the inertia tensor of each link as it reads it.
struct MujocoInput {
  std::string text;
  std::map<std::string, Eigen::Matrix3d> inertia;  // about the COM, link-frame axes
};

/// MuJoCo's URDF importer fuses every link reached through a fixed joint into its parent by
/// default (compiler fusestatic="true"), and with it the tool frames panda_hand_tcp, ee_link and
/// iiwa_link_ee and link frames such as yumi's gripper_r_base; <mujoco><compiler
/// fusestatic="false"/> keeps them as bodies (welded, no dof), so every URDF link has its body
/// and the tool pose and Jacobian come from the tool body itself. The dynamics do not change
/// either way. The file itself is left untouched: the patched text (without its shapes, see
/// urdf_without_geometry) goes to MuJoCo through its virtual file system.
MujocoInput mujoco_urdf(const Robot& robot) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf_without_geometry(robot.urdf_path).c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("MuJoCo peer: cannot read " + robot.urdf_path);
  tinyxml2::XMLElement* root = doc.FirstChildElement("robot");
  if (!root) throw std::runtime_error("MuJoCo peer: no <robot> in " + robot.urdf_path);
  tinyxml2::XMLElement* mujoco = doc.NewElement("mujoco");
  tinyxml2::XMLElement* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("fusestatic", "false");
  mujoco->InsertEndChild(compiler);
  root->InsertFirstChild(mujoco);
  make_unobservable_inertia_valid(root, robot.root_link);

  MujocoInput input;
  for (const tinyxml2::XMLElement* link = root->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link"))
    if (const tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial"))
      input.inertia[link->Attribute("name")] = read_inertial(inertial).inertia;
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  input.text = printer.CStr();
  return input;
}

/// MuJoCo keeps a body's inertia as principal moments (body_inertia) and the rotation of the
/// principal axes (body_iquat). Its compiler diagonalizes the URDF tensor with an iterative 3x3
/// eigensolver that stops early: the panda's tensors come back off by up to 6e-8 relative (link
/// 2's ixx 0.0079619995 for 0.007962), and B with them by 2e-8. The same diagonalization done to
/// machine precision replaces the compiler's. Its axes need not be the body axes even where the
/// compiler's were (the UR5's diagonal tensors), so the body is marked as having an inertial
/// frame of its own: mj_kinematics skips body_iquat for a body_sameframe body.
void set_principal_inertia(mjModel* m, int body, const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  Eigen::Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // a rotation, for the quaternion
  const Eigen::Quaterniond rotation(axes);
  const mjtNum quaternion[4] = {rotation.w(), rotation.x(), rotation.y(), rotation.z()};
  std::copy(quaternion, quaternion + 4, m->body_iquat + 4 * body);
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] = eigen.eigenvalues()[k];
  m->body_sameframe[body] = 0;
  m->body_simple[body] = 0;
}

class MujocoPeer final : public Peer {
 public:
  friend MujocoObjects peers::load_mujoco(const Robot& robot);

  explicit MujocoPeer(const Robot& robot) {
    const MujocoInput input = mujoco_urdf(robot);
    const std::string& text = input.text;
    const char* file = "robot.urdf";
    auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(text.size())) != 0)
      throw std::runtime_error("MuJoCo peer: cannot create the in-memory file");
    const int index = mj_findFileVFS(vfs.get(), file);
    std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[index]));
    char error[1000] = "";
    model_.reset(mj_loadXML(file, vfs.get(), error, sizeof error));
    mj_deleteVFS(vfs.get());
    if (!model_)
      throw std::runtime_error("MuJoCo could not load " + robot.urdf_path + ": " + error);
    mjModel* m = model_.get();
    data_.reset(mj_makeData(m));
    for (const auto& [link, inertia] : input.inertia) {
      const int body = mj_name2id(m, mjOBJ_BODY, link.c_str());
      if (body > 0) set_principal_inertia(m, body, inertia);  // body 0, the world, never moves
    }

    if (m->nv != static_cast<int>(robot.joint_names.size()))
      throw std::runtime_error("MuJoCo peer: the model has a different number of dofs");
    // MuJoCo (2.2) ignores <mimic>: every joint is a dof of its own, none coupled by an equality
    // constraint (none of which would enter mj_rne anyway).
    if (m->neq != 0) throw std::runtime_error("MuJoCo peer: the model has equality constraints");
    // MuJoCo numbers dofs in body-tree order; map them to dyngen's order by name.
    for (const std::string& name : robot.joint_names) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (joint < 0) throw std::runtime_error("MuJoCo peer: no joint " + name);
      qpos_index_.push_back(m->jnt_qposadr[joint]);
      dof_index_.push_back(m->jnt_dofadr[joint]);
    }

    // MuJoCo's URDF importer reads <dynamics damping friction> into dof_damping and
    // dof_frictionloss (kept for friction()) and has its own armature (rotor inertia added to the
    // diagonal of M); the rigid-body quantities exclude them all, so zero them whatever the
    // importer's defaults.
    damping_.resize(m->nv);
    coulomb_.resize(m->nv);
    for (int i = 0; i < m->nv; ++i) {
      damping_[i] = m->dof_damping[dof_index_[static_cast<size_t>(i)]];
      coulomb_[i] = m->dof_frictionloss[dof_index_[static_cast<size_t>(i)]];
    }
    for (int i = 0; i < m->nv; ++i)
      m->dof_armature[i] = m->dof_damping[i] = m->dof_frictionloss[i] = 0.0;
    for (int j = 0; j < m->njnt; ++j) m->jnt_stiffness[j] = 0.0;
    m->opt.gravity[0] = 0.0;
    m->opt.gravity[1] = 0.0;
    m->opt.gravity[2] = -9.81;

    // The URDF root link is MuJoCo's world body (a link named "world", as iiwa14's and yumi's) or
    // a body welded to it at the origin, so world coordinates are dyngen's base frame.
    tool_ = body(robot.tip_link);
  }

  Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) override { return pose(q, tool_); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) override { return body_jacobian(q, tool_); }

  bool has_link(const std::string& link) const override {
    return mj_name2id(model_.get(), mjOBJ_BODY, link.c_str()) >= 0;
  }
  Eigen::Matrix4d link_pose(const Eigen::VectorXd& q, const std::string& link) override {
    return pose(q, body(link));
  }
  Eigen::MatrixXd link_jacobian(const Eigen::VectorXd& q, const std::string& link) override {
    return body_jacobian(q, body(link));
  }

  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) override {
    set_state(q);
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
    mj_crb(model_.get(), data_.get());  // qM, MuJoCo's sparse lower triangle
    const int nv = model_->nv;
    std::vector<mjtNum> dense(nv * nv);
    mj_fullM(model_.get(), dense.data(), data_->qM);
    Eigen::MatrixXd b(nv, nv);
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nv; ++j) b(i, j) = dense[dof_index_[i] * nv + dof_index_[j]];
    return b;
  }

  // MuJoCo's bias force at rest is gravity alone, with dyngen's sign (qfrc_bias is the force
  // the actuators must supply: M qacc + qfrc_bias = qfrc_applied).
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) override {
    return rne(q, Eigen::VectorXd::Zero(q.size()), Eigen::VectorXd::Zero(q.size()), false, {});
  }

  // mj_rne with flg_acc = 1 is M qacc + C qvel + gravity, the smooth inverse dynamics without
  // mj_inverse's constraint, passive and armature terms.
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) override {
    return rne(q, qd, qdd, true, {});
  }

  // mj_rne takes no Cartesian forces (xfrc_applied enters only mj_fwdAcceleration); mj_applyFT
  // turns each wrench, applied at the body's frame origin, into MuJoCo's generalized force
  // J_p^T f + J_r^T mu, which the actuators must supply on top.
  Eigen::VectorXd inverse_dynamics_with_wrenches(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd,
                                                 const std::vector<LinkWrench>& wrenches) override {
    return rne(q, qd, qdd, true, wrenches);
  }

  Eigen::VectorXd friction(const Eigen::VectorXd& qd) override {
    return viscous_and_coulomb(damping_, coulomb_, qd);
  }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  int body(const std::string& link) const {
    const int id = mj_name2id(model_.get(), mjOBJ_BODY, link.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo peer: no body " + link);
    return id;
  }

  void set_state(const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < qpos_index_.size(); ++i) data_->qpos[qpos_index_[i]] = q[i];
  }

  Eigen::Matrix4d pose(const Eigen::VectorXd& q, int body) {
    set_state(q);
    mj_kinematics(model_.get(), data_.get());
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) pose(row, col) = data_->xmat[9 * body + 3 * row + col];
      pose(row, 3) = data_->xpos[3 * body + row];
    }
    return pose;
  }

  // mj_jacBody: the Jacobian of the body's frame origin (xpos), linear (jacp) and angular (jacr)
  // parts as separate 3 x nv world-frame blocks; stacked linear first as dyngen's.
  Eigen::MatrixXd body_jacobian(const Eigen::VectorXd& q, int body) {
    set_state(q);
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());  // mj_jac works from cdof and subtree_com
    const int nv = model_->nv;
    std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
    mj_jacBody(model_.get(), data_.get(), jacp.data(), jacr.data(), body);
    Eigen::MatrixXd j(6, nv);
    for (int i = 0; i < nv; ++i)
      for (int row = 0; row < 3; ++row) {
        j(row, i) = jacp[row * nv + dof_index_[i]];
        j(row + 3, i) = jacr[row * nv + dof_index_[i]];
      }
    return j;
  }

  Eigen::VectorXd rne(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, bool with_acceleration,
                      const std::vector<LinkWrench>& wrenches) {
    set_state(q);
    for (std::size_t i = 0; i < dof_index_.size(); ++i) {
      data_->qvel[dof_index_[i]] = qd[i];
      data_->qacc[dof_index_[i]] = qdd[i];
    }
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
    mj_comVel(model_.get(), data_.get());  // cvel and cdof_dot, read by mj_rne
    const int nv = model_->nv;
    std::vector<mjtNum> tau(nv);
    mj_rne(model_.get(), data_.get(), with_acceleration ? 1 : 0, tau.data());
    for (const auto& [link, wrench] : wrenches) {
      const int id = body(link);
      mjtNum force[3], torque[3];
      for (int k = 0; k < 3; ++k) {
        force[k] = wrench[k];
        torque[k] = wrench[k + 3];
      }
      mj_applyFT(model_.get(), data_.get(), force, torque, data_->xpos + 3 * id, id, tau.data());
    }
    Eigen::VectorXd out(nv);
    for (int i = 0; i < nv; ++i) out[i] = tau[dof_index_[i]];
    return out;
  }

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::vector<int> qpos_index_, dof_index_;  // MuJoCo's addresses of dyngen's joint i
  Eigen::VectorXd damping_, coulomb_;        // as the importer read them, dyngen's order
  int tool_ = -1;
};

}  // namespace

std::unique_ptr<Peer> make_mujoco_peer(const Robot& robot) {
  return std::make_unique<MujocoPeer>(robot);
}

MujocoObjects load_mujoco(const Robot& robot) {
  auto peer = std::make_unique<MujocoPeer>(robot);
  MujocoObjects out;
  out.model = peer->model_.get();
  out.qpos_index = peer->qpos_index_;
  out.dof_index = peer->dof_index_;
  out.tool = peer->tool_;
  out.owner = std::move(peer);
  return out;
}

}  // namespace peers
