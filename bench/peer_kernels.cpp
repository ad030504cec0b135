// The timed kernels of dyngen's runtime and of the three peer libraries, on the objects the
// tests/peers cross-check loads (tests/peers/peer_objects.hpp). Everything a call needs is
// allocated here, outside the timed region; what a call does is what a user of the library pays per
// state: hand it the state, run the computation, get the result (left in the library's own layout
// and joint order; only `value`, for the agreement check, converts). States are handed over in the
// library's joint order, pre-permuted, as its user would hold them.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <stdexcept>
#include <string>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "model/robot_loader.hpp"
#include "peer_bench.hpp"
#include "peer_objects.hpp"
#include "support/chain_from_model.hpp"

namespace bench {

namespace {

using Index = std::vector<int>;  // index[i]: the library's index of dyngen's joint i

peers::Robot describe(const RobotEntry& robot) {
  return peers::describe_robot(robot.urdf_path, robot.joint_names);
}

/// v (dyngen order) in the library's order.
Eigen::VectorXd permuted(const double* v, const Index& index) {
  Eigen::VectorXd out(index.size());
  for (std::size_t i = 0; i < index.size(); ++i) out[index[i]] = v[i];
  return out;
}

/// The library's vector or matrix back in dyngen's joint order.
Eigen::MatrixXd vector_back(const double* v, const Index& index) {
  Eigen::VectorXd out(index.size());
  for (std::size_t i = 0; i < index.size(); ++i) out[i] = v[index[i]];
  return out;
}

template <class Matrix>
Eigen::MatrixXd matrix_back(const Matrix& m, const Index& index) {
  const int n = static_cast<int>(index.size());
  Eigen::MatrixXd out(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out(i, j) = m(index[i], index[j]);
  return out;
}

Eigen::MatrixXd side_by_side(const Eigen::MatrixXd& b, const Eigen::MatrixXd& h) {
  Eigen::MatrixXd out(b.rows(), b.cols() + 1);
  out << b, h;
  return out;
}

/// Which quantities a robot's kernels time. A serial robot: every quantity but the frame ones
/// (its tool's pose and Jacobian are forward_kinematics and jacobian). A tree: the five of
/// tree_kernels.cpp, the named frame's pose and Jacobian standing for the tool's.
bool wanted(const RobotEntry& robot, const std::string& quantity) {
  const bool frame_quantity = quantity == "frame_pose" || quantity == "frame_jacobian";
  if (!robot.is_tree()) return !frame_quantity;
  return frame_quantity || quantity == "inverse_dynamics" || quantity == "mass_matrix" ||
         quantity == "gravity";
}

/// The names the pose and Jacobian kernels go by: the tool's for a serial robot, the named
/// frame's for a tree.
const char* pose_quantity(const RobotEntry& robot) {
  return robot.is_tree() ? "frame_pose" : "forward_kinematics";
}
const char* jacobian_quantity(const RobotEntry& robot) {
  return robot.is_tree() ? "frame_jacobian" : "jacobian";
}

/// The joint friction the library read from the URDF (<dynamics damping friction>, dyngen's
/// order) at state s: dyngen's inverse dynamics includes it, the libraries' rigid-body solvers
/// do not, so their torque gets it added for the agreement check only (the timed code is the
/// library's solver alone). Zero for the serial URDFs, which have none.
Eigen::VectorXd peer_friction(peers::Peer& peer, const States& st, int s) {
  return peer.friction(Eigen::Map<const Eigen::VectorXd>(st.qd_at(s), st.dof));
}

}  // namespace

// ---- dyngen's runtime: the numeric reference the generated code is tested against. Its API
// returns Eigen objects by value (one heap allocation or more per call), which is part of its
// cost as a user sees it.

std::vector<Kernel> runtime_kernels(const RobotEntry& robot, std::shared_ptr<const States> st) {
  auto chain = std::make_shared<const dyngen::Chain>(
      dyngen::chain_from_model(dyngen::model::load_robot(robot.urdf_path)));
  const int n = st->dof;
  using Vec = Eigen::Map<const Eigen::VectorXd>;
  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    if (wanted(robot, quantity))
      out.push_back(make_kernel(robot.name, quantity, "runtime_NE", st, call, read));
  };
  {
    auto tau = std::make_shared<Eigen::VectorXd>();
    add(
        "inverse_dynamics",
        [=](int s) {
          *tau = dyngen::inverse_dynamics(*chain, Vec(st->q_at(s), n), Vec(st->qd_at(s), n),
                                          Vec(st->qdd_at(s), n));
          escape(tau->data());
        },
        [tau] { return *tau; });
  }
  {
    auto b = std::make_shared<Eigen::MatrixXd>();
    add(
        "mass_matrix",
        [=](int s) {
          *b = dyngen::mass_matrix(*chain, Vec(st->q_at(s), n));
          escape(b->data());
        },
        [b] { return *b; });
  }
  {
    auto g = std::make_shared<Eigen::VectorXd>();
    add(
        "gravity",
        [=](int s) {
          *g = dyngen::gravity_torque(*chain, Vec(st->q_at(s), n));
          escape(g->data());
        },
        [g] { return *g; });
  }
  {
    // C qd: one Newton-Euler pass without gravity and acceleration.
    auto c = std::make_shared<Eigen::VectorXd>();
    auto zero = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(n));
    dyngen::InverseDynamicsOptions options;
    options.include_gravity = false;
    options.include_friction = false;
    add(
        "coriolis_vector",
        [=](int s) {
          *c = dyngen::inverse_dynamics(*chain, Vec(st->q_at(s), n), Vec(st->qd_at(s), n), *zero,
                                        options);
          escape(c->data());
        },
        [c] { return *c; });
  }
  {
    // C qd + g: the runtime's nonlinear_effects has no friction term; these URDFs have none.
    auto h = std::make_shared<Eigen::VectorXd>();
    add(
        "nonlinear_effects",
        [=](int s) {
          *h = dyngen::nonlinear_effects(*chain, Vec(st->q_at(s), n), Vec(st->qd_at(s), n));
          escape(h->data());
        },
        [h] { return *h; });
  }
  {
    auto b = std::make_shared<Eigen::MatrixXd>();
    auto h = std::make_shared<Eigen::VectorXd>();
    add(
        "mass_matrix_and_nonlinear_effects",
        [=](int s) {
          *b = dyngen::mass_matrix(*chain, Vec(st->q_at(s), n));
          *h = dyngen::nonlinear_effects(*chain, Vec(st->q_at(s), n), Vec(st->qd_at(s), n));
          escape(b->data());
          escape(h->data());
        },
        [b, h] { return side_by_side(*b, *h); });
  }
  {
    auto j = std::make_shared<Eigen::Matrix<double, 6, Eigen::Dynamic>>();
    add(
        "jacobian",
        [=](int s) {
          *j = dyngen::geometric_jacobian(*chain, Vec(st->q_at(s), n));
          escape(j->data());
        },
        [j] { return *j; });
  }
  {
    auto pose = std::make_shared<Eigen::Isometry3d>();
    add(
        "forward_kinematics",
        [=](int s) {
          *pose = dyngen::forward_kinematics(*chain, Vec(st->q_at(s), n));
          escape(pose->data());
        },
        [pose] { return pose->matrix(); });
  }
  if (robot.is_tree()) {
    // The named frame, by its index in Chain::frames (every URDF link is one).
    int frame = -1;
    for (std::size_t f = 0; f < chain->frames.size(); ++f)
      if (chain->frames[f].name == robot.frame) frame = static_cast<int>(f);
    if (frame < 0) throw std::runtime_error("runtime: no frame " + robot.frame);
    auto pose = std::make_shared<Eigen::Isometry3d>();
    add(
        "frame_pose",
        [=](int s) {
          *pose = dyngen::frame_pose(*chain, Vec(st->q_at(s), n), frame);
          escape(pose->data());
        },
        [pose] { return pose->matrix(); });
    auto j = std::make_shared<Eigen::Matrix<double, 6, Eigen::Dynamic>>();
    add(
        "frame_jacobian",
        [=](int s) {
          *j = dyngen::frame_jacobian(*chain, Vec(st->q_at(s), n), frame);
          escape(j->data());
        },
        [j] { return *j; });
  }
  return out;
}

// ---- Orocos KDL: one solver object per kernel, constructed (and so preallocated) here.

namespace {

void kdl_check(int status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("KDL ") + what + " failed");
}

}  // namespace

std::vector<Kernel> kdl_tree_kernels(const RobotEntry& robot, std::shared_ptr<const States> st);

std::vector<Kernel> kdl_kernels(const RobotEntry& robot, std::shared_ptr<const States> st) {
  if (robot.is_tree()) return kdl_tree_kernels(robot, st);
  auto objects = std::make_shared<peers::KdlObjects>(peers::load_kdl(describe(robot)));
  if (!objects->chain) throw std::runtime_error("KDL: " + robot.name + " is not a chain");
  const KDL::Chain& chain = *objects->chain;
  const Index& index = objects->kdl_index;
  const int n = st->dof;
  const auto to_kdl = [&](const double* v) {
    KDL::JntArray a(n);
    a.data = permuted(v, index);
    return a;
  };
  // The states as JntArrays, in KDL's joint order.
  struct KdlStates {
    std::vector<KDL::JntArray> q, qd, qdd;
  };
  auto ks = std::make_shared<KdlStates>();
  for (int s = 0; s < st->count; ++s) {
    ks->q.push_back(to_kdl(st->q_at(s)));
    ks->qd.push_back(to_kdl(st->qd_at(s)));
    ks->qdd.push_back(to_kdl(st->qdd_at(s)));
  }
  const KDL::Vector gravity = peers::kdl_gravity();

  std::vector<Kernel> out;
  // Every lambda holds `objects`, which owns the chain the solvers refer to.
  const auto add = [&](const char* quantity, auto call, auto read) {
    out.push_back(make_kernel(robot.name, quantity, "KDL", st, call, read));
  };
  {
    struct Buffers {
      KDL::ChainIdSolver_RNE solver;
      KDL::Wrenches no_external;
      KDL::JntArray tau;
    };
    auto b = std::make_shared<Buffers>(
        Buffers{KDL::ChainIdSolver_RNE(chain, gravity),
                KDL::Wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()), KDL::JntArray(n)});
    add(
        "inverse_dynamics",
        [objects, ks, b](int s) {
          kdl_check(b->solver.CartToJnt(ks->q[s], ks->qd[s], ks->qdd[s], b->no_external, b->tau),
                    "CartToJnt");
          escape(b->tau.data.data());
        },
        [b, index, objects, st](int s) {
          return Eigen::MatrixXd(vector_back(b->tau.data.data(), index) +
                                 peer_friction(*objects->owner, *st, s));
        });
  }
  {
    // ChainFdSolver_RNE: B by n RNE calls, then a Cholesky solve (the states' qdd are the torques).
    struct Buffers {
      KDL::ChainFdSolver_RNE solver;
      KDL::Wrenches no_external;
      KDL::JntArray qdd;
    };
    auto b = std::make_shared<Buffers>(
        Buffers{KDL::ChainFdSolver_RNE(chain, gravity),
                KDL::Wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()), KDL::JntArray(n)});
    add(
        "forward_dynamics",
        [objects, ks, b](int s) {
          kdl_check(b->solver.CartToJnt(ks->q[s], ks->qd[s], ks->qdd[s], b->no_external, b->qdd),
                    "ChainFdSolver_RNE::CartToJnt");
          escape(b->qdd.data.data());
        },
        [b, index] { return vector_back(b->qdd.data.data(), index); });
  }
  auto dyn = std::make_shared<KDL::ChainDynParam>(chain, gravity);
  {
    auto m = std::make_shared<KDL::JntSpaceInertiaMatrix>(n);
    add(
        "mass_matrix",
        [objects, ks, dyn, m](int s) {
          kdl_check(dyn->JntToMass(ks->q[s], *m), "JntToMass");
          escape(m->data.data());
        },
        [m, index] { return matrix_back(m->data, index); });
  }
  {
    auto g = std::make_shared<KDL::JntArray>(n);
    add(
        "gravity",
        [objects, ks, dyn, g](int s) {
          kdl_check(dyn->JntToGravity(ks->q[s], *g), "JntToGravity");
          escape(g->data.data());
        },
        [g, index] { return vector_back(g->data.data(), index); });
  }
  {
    auto c = std::make_shared<KDL::JntArray>(n);
    add(
        "coriolis_vector",
        [objects, ks, dyn, c](int s) {
          kdl_check(dyn->JntToCoriolis(ks->q[s], ks->qd[s], *c), "JntToCoriolis");
          escape(c->data.data());
        },
        [c, index] { return vector_back(c->data.data(), index); });
  }
  {
    // KDL has no C qd + g in one call: the two solver calls and the sum.
    struct Buffers {
      KDL::JntArray c, g, h;
    };
    auto b =
        std::make_shared<Buffers>(Buffers{KDL::JntArray(n), KDL::JntArray(n), KDL::JntArray(n)});
    add(
        "nonlinear_effects",
        [objects, ks, dyn, b](int s) {
          kdl_check(dyn->JntToCoriolis(ks->q[s], ks->qd[s], b->c), "JntToCoriolis");
          kdl_check(dyn->JntToGravity(ks->q[s], b->g), "JntToGravity");
          KDL::Add(b->c, b->g, b->h);
          escape(b->h.data.data());
        },
        [b, index] { return vector_back(b->h.data.data(), index); });
  }
  {
    struct Buffers {
      KDL::JntSpaceInertiaMatrix m;
      KDL::JntArray c, g, h;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::JntSpaceInertiaMatrix(n), KDL::JntArray(n),
                                               KDL::JntArray(n), KDL::JntArray(n)});
    add(
        "mass_matrix_and_nonlinear_effects",
        [objects, ks, dyn, b](int s) {
          kdl_check(dyn->JntToMass(ks->q[s], b->m), "JntToMass");
          kdl_check(dyn->JntToCoriolis(ks->q[s], ks->qd[s], b->c), "JntToCoriolis");
          kdl_check(dyn->JntToGravity(ks->q[s], b->g), "JntToGravity");
          KDL::Add(b->c, b->g, b->h);
          escape(b->m.data.data());
          escape(b->h.data.data());
        },
        [b, index] {
          return side_by_side(matrix_back(b->m.data, index), vector_back(b->h.data.data(), index));
        });
  }
  {
    struct Buffers {
      KDL::ChainJntToJacSolver solver;
      KDL::Jacobian j;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::ChainJntToJacSolver(chain), KDL::Jacobian(n)});
    add(
        "jacobian",
        [objects, ks, b](int s) {
          kdl_check(b->solver.JntToJac(ks->q[s], b->j), "JntToJac");
          escape(b->j.data.data());
        },
        [b, index] {
          Eigen::MatrixXd j(6, index.size());
          for (std::size_t i = 0; i < index.size(); ++i) j.col(i) = b->j.data.col(index[i]);
          return j;
        });
  }
  {
    struct Buffers {
      KDL::ChainFkSolverPos_recursive solver;
      KDL::Frame tool;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::ChainFkSolverPos_recursive(chain), {}});
    add(
        "forward_kinematics",
        [objects, ks, b](int s) {
          kdl_check(b->solver.JntToCart(ks->q[s], b->tool), "JntToCart");
          escape(&b->tool);
        },
        [b] {
          Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
          for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col) pose(row, col) = b->tool.M(row, col);
            pose(row, 3) = b->tool.p[row];
          }
          return pose;
        });
  }
  return out;
}

// ---- Orocos KDL on a kinematic tree: the tree solvers (TreeIdSolver_RNE,
// TreeFkSolverPos_recursive, TreeJntToJacSolver) on the KDL::Tree tests/peers builds (kdl_parser's
// construction). KDL has no
// tree counterpart of ChainDynParam (no mass matrix, gravity or Coriolis solver for a Tree), and
// ChainDynParam cannot serve a branching tree (no root -> tip chain holds every joint): the mass
// matrix is n TreeIdSolver_RNE calls without gravity at rest, qdd = e_j giving column j, and
// gravity one call with qd = qdd = 0, as a KDL user on a tree would compute them.

std::vector<Kernel> kdl_tree_kernels(const RobotEntry& robot, std::shared_ptr<const States> st) {
  auto objects = std::make_shared<peers::KdlObjects>(peers::load_kdl(describe(robot)));
  const KDL::Tree& tree = *objects->tree;
  const Index& index = objects->tree_index;
  const int n = st->dof;
  if (static_cast<int>(tree.getNrOfJoints()) != n)
    throw std::runtime_error("KDL: the tree has a different number of joints");
  if (!tree.getSegments().count(robot.frame))
    throw std::runtime_error("KDL: no segment " + robot.frame);
  const auto to_kdl = [&](const double* v) {
    KDL::JntArray a(n);
    a.data = permuted(v, index);
    return a;
  };
  struct KdlStates {
    std::vector<KDL::JntArray> q, qd, qdd;
  };
  auto ks = std::make_shared<KdlStates>();
  for (int s = 0; s < st->count; ++s) {
    ks->q.push_back(to_kdl(st->q_at(s)));
    ks->qd.push_back(to_kdl(st->qd_at(s)));
    ks->qdd.push_back(to_kdl(st->qdd_at(s)));
  }
  const KDL::Vector gravity = peers::kdl_gravity();
  const std::string frame = robot.frame;

  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    out.push_back(make_kernel(robot.name, quantity, "KDL", st, call, read));
  };
  {
    struct Buffers {
      KDL::TreeIdSolver_RNE solver;
      KDL::WrenchMap no_external;
      KDL::JntArray tau;
    };
    auto b = std::make_shared<Buffers>(
        Buffers{KDL::TreeIdSolver_RNE(tree, gravity), KDL::WrenchMap(), KDL::JntArray(n)});
    add(
        "inverse_dynamics",
        [objects, ks, b](int s) {
          kdl_check(b->solver.CartToJnt(ks->q[s], ks->qd[s], ks->qdd[s], b->no_external, b->tau),
                    "CartToJnt");
          escape(b->tau.data.data());
        },
        [b, index, objects, st](int s) {
          return Eigen::MatrixXd(vector_back(b->tau.data.data(), index) +
                                 peer_friction(*objects->owner, *st, s));
        });
  }
  {
    // Column j of B: the torque of qdd = e_j at rest without gravity (unit accelerations
    // prepared in KDL's joint order; the column lands in B's KDL-ordered column j).
    struct Buffers {
      KDL::TreeIdSolver_RNE solver;
      KDL::WrenchMap no_external;
      KDL::JntArray zero, tau;
      std::vector<KDL::JntArray> unit;
      KDL::JntSpaceInertiaMatrix m;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::TreeIdSolver_RNE(tree, KDL::Vector::Zero()),
                                               KDL::WrenchMap(),
                                               KDL::JntArray(n),
                                               KDL::JntArray(n),
                                               {},
                                               KDL::JntSpaceInertiaMatrix(n)});
    for (int j = 0; j < n; ++j) {
      b->unit.emplace_back(n);
      b->unit.back()(j) = 1.0;
    }
    add(
        "mass_matrix",
        [objects, ks, b, n](int s) {
          for (int j = 0; j < n; ++j) {
            kdl_check(b->solver.CartToJnt(ks->q[s], b->zero, b->unit[j], b->no_external, b->tau),
                      "CartToJnt");
            b->m.data.col(j) = b->tau.data;
          }
          escape(b->m.data.data());
        },
        [b, index] { return matrix_back(b->m.data, index); });
  }
  {
    struct Buffers {
      KDL::TreeIdSolver_RNE solver;
      KDL::WrenchMap no_external;
      KDL::JntArray zero, g;
    };
    auto b =
        std::make_shared<Buffers>(Buffers{KDL::TreeIdSolver_RNE(tree, gravity), KDL::WrenchMap(),
                                          KDL::JntArray(n), KDL::JntArray(n)});
    add(
        "gravity",
        [objects, ks, b](int s) {
          kdl_check(b->solver.CartToJnt(ks->q[s], b->zero, b->zero, b->no_external, b->g),
                    "CartToJnt");
          escape(b->g.data.data());
        },
        [b, index] { return vector_back(b->g.data.data(), index); });
  }
  {
    struct Buffers {
      KDL::TreeFkSolverPos_recursive solver;
      KDL::Frame pose;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::TreeFkSolverPos_recursive(tree), {}});
    add(
        "frame_pose",
        [objects, ks, b, frame](int s) {
          kdl_check(b->solver.JntToCart(ks->q[s], b->pose, frame), "JntToCart");
          escape(&b->pose);
        },
        [b] {
          Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
          for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col) pose(row, col) = b->pose.M(row, col);
            pose(row, 3) = b->pose.p[row];
          }
          return pose;
        });
  }
  {
    // TreeJntToJacSolver fills the columns of the joints on the segment's path (and zeroes the
    // Jacobian first); its rows are dyngen's (linear; angular), about the segment's origin, base
    // axes.
    struct Buffers {
      KDL::TreeJntToJacSolver solver;
      KDL::Jacobian j;
    };
    auto b = std::make_shared<Buffers>(Buffers{KDL::TreeJntToJacSolver(tree), KDL::Jacobian(n)});
    KDL::SetToZero(b->j);
    add(
        "frame_jacobian",
        [objects, ks, b, frame](int s) {
          kdl_check(b->solver.JntToJac(ks->q[s], b->j, frame), "JntToJac");
          escape(b->j.data.data());
        },
        [b, index] {
          Eigen::MatrixXd j(6, index.size());
          for (std::size_t i = 0; i < index.size(); ++i) j.col(i) = b->j.data.col(index[i]);
          return j;
        });
  }
  return out;
}

// ---- DART: one Skeleton shared by the kernels; every call sets all the state its quantity
// depends on (DART caches results until a setter dirties them), so nothing carries over.

std::vector<Kernel> dart_kernels(const RobotEntry& robot, std::shared_ptr<const States> st) {
  auto objects = std::make_shared<peers::DartObjects>(peers::load_dart(describe(robot)));
  const Index& index = objects->dof_index;
  struct DartStates {
    std::vector<Eigen::VectorXd> q, qd, qdd;
  };
  auto ds = std::make_shared<DartStates>();
  for (int s = 0; s < st->count; ++s) {
    ds->q.push_back(permuted(st->q_at(s), index));
    ds->qd.push_back(permuted(st->qd_at(s), index));
    ds->qdd.push_back(permuted(st->qdd_at(s), index));
  }
  dart::dynamics::Skeleton* sk = objects->skeleton.get();
  // The tool, or a tree's named frame: the body of that URDF link.
  const dart::dynamics::BodyNode* tool =
      robot.is_tree() ? sk->getBodyNode(robot.frame) : objects->tool;
  if (!tool) throw std::runtime_error("DART: no body " + robot.frame);

  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    if (wanted(robot, quantity))
      out.push_back(make_kernel(robot.name, quantity, "DART", st, call, read));
  };
  {
    auto tau = std::make_shared<Eigen::VectorXd>();
    add(
        "inverse_dynamics",
        [objects, ds, sk, tau](int s) {
          sk->setPositions(ds->q[s]);
          sk->setVelocities(ds->qd[s]);
          sk->setAccelerations(ds->qdd[s]);
          sk->computeInverseDynamics(/*withExternalForces=*/false, /*withDampingForces=*/false,
                                     /*withSpringForces=*/false);
          *tau = sk->getForces();
          escape(tau->data());
        },
        [tau, index, objects, st](int s) {
          return Eigen::MatrixXd(vector_back(tau->data(), index) +
                                 peer_friction(*objects->owner, *st, s));
        });
  }
  {
    auto m = std::make_shared<const Eigen::MatrixXd*>();
    add(
        "mass_matrix",
        [objects, ds, sk, m](int s) {
          sk->setPositions(ds->q[s]);
          *m = &sk->getMassMatrix();
          escape((*m)->data());
        },
        [m, index] { return matrix_back(**m, index); });
  }
  {
    auto g = std::make_shared<const Eigen::VectorXd*>();
    add(
        "gravity",
        [objects, ds, sk, g](int s) {
          sk->setPositions(ds->q[s]);
          *g = &sk->getGravityForces();
          escape((*g)->data());
        },
        [g, index] { return vector_back((*g)->data(), index); });
  }
  {
    auto c = std::make_shared<const Eigen::VectorXd*>();
    add(
        "coriolis_vector",
        [objects, ds, sk, c](int s) {
          sk->setPositions(ds->q[s]);
          sk->setVelocities(ds->qd[s]);
          *c = &sk->getCoriolisForces();
          escape((*c)->data());
        },
        [c, index] { return vector_back((*c)->data(), index); });
  }
  {
    auto h = std::make_shared<const Eigen::VectorXd*>();
    add(
        "nonlinear_effects",
        [objects, ds, sk, h](int s) {
          sk->setPositions(ds->q[s]);
          sk->setVelocities(ds->qd[s]);
          *h = &sk->getCoriolisAndGravityForces();
          escape((*h)->data());
        },
        [h, index] { return vector_back((*h)->data(), index); });
  }
  {
    auto mh = std::make_shared<std::pair<const Eigen::MatrixXd*, const Eigen::VectorXd*>>();
    add(
        "mass_matrix_and_nonlinear_effects",
        [objects, ds, sk, mh](int s) {
          sk->setPositions(ds->q[s]);
          sk->setVelocities(ds->qd[s]);
          mh->first = &sk->getMassMatrix();
          mh->second = &sk->getCoriolisAndGravityForces();
          escape(mh->first->data());
          escape(mh->second->data());
        },
        [mh, index] {
          return side_by_side(matrix_back(*mh->first, index),
                              vector_back(mh->second->data(), index));
        });
  }
  {
    // The articulated-body forward dynamics (the states' qdd are the torques).
    auto qdd = std::make_shared<Eigen::VectorXd>();
    add(
        "forward_dynamics",
        [objects, ds, sk, qdd](int s) {
          sk->setPositions(ds->q[s]);
          sk->setVelocities(ds->qd[s]);
          sk->setForces(ds->qdd[s]);
          sk->computeForwardDynamics();
          *qdd = sk->getAccelerations();
          escape(qdd->data());
        },
        [qdd, index] { return vector_back(qdd->data(), index); });
  }
  {
    auto m = std::make_shared<const Eigen::MatrixXd*>();
    add(
        "inverse_mass_matrix",
        [objects, ds, sk, m](int s) {
          sk->setPositions(ds->q[s]);
          *m = &sk->getInvMassMatrix();
          escape((*m)->data());
        },
        [m, index] { return matrix_back(**m, index); });
  }
  {
    // Returned by value (a heap-allocated 6 x n), DART's API for a world-frame Jacobian.
    auto j = std::make_shared<dart::math::Jacobian>();
    add(
        jacobian_quantity(robot),
        [objects, ds, sk, tool, j](int s) {
          sk->setPositions(ds->q[s]);
          *j = sk->getWorldJacobian(tool);
          escape(j->data());
        },
        [j, index] {
          // Angular rows first in DART: swap the blocks (see tests/peers/dart_peer.cpp).
          Eigen::MatrixXd out(6, index.size());
          for (std::size_t i = 0; i < index.size(); ++i) {
            out.block<3, 1>(0, i) = j->block<3, 1>(3, index[i]);
            out.block<3, 1>(3, i) = j->block<3, 1>(0, index[i]);
          }
          return out;
        });
  }
  {
    auto pose = std::make_shared<const Eigen::Isometry3d*>();
    add(
        pose_quantity(robot),
        [objects, ds, sk, tool, pose](int s) {
          sk->setPositions(ds->q[s]);
          *pose = &tool->getWorldTransform();
          escape((*pose)->data());
        },
        [pose] { return (*pose)->matrix(); });
  }
  return out;
}

// ---- MuJoCo: one mjData per kernel, and per call the stages of its smooth-dynamics pipeline
// the quantity needs, no more (no collision, constraint, passive force or actuation stage).
//   forward_kinematics  mj_kinematics
//   jacobian            mj_kinematics, mj_comPos, mj_jacBody
//   mass_matrix         mj_kinematics, mj_comPos, mj_crb, mj_fullM (dense from sparse qM)
//   gravity             mj_kinematics, mj_comPos, mj_rne(flg_acc = 0); this mjData's qvel
//                       stays zero, so its cvel and cdof_dot stay zero and mj_comVel is skipped
//   coriolis_vector     mj_kinematics, mj_comPos, mj_comVel, mj_rne(0), on a copy of the model
//                       with zero gravity (MuJoCo's bias force always includes gravity)
//   nonlinear_effects   mj_kinematics, mj_comPos, mj_comVel, mj_rne(0)  (= qfrc_bias)
//   inverse_dynamics    mj_kinematics, mj_comPos, mj_comVel, mj_rne(flg_acc = 1)
//   mass + nonlinear    mj_kinematics, mj_comPos, mj_crb, mj_fullM, mj_comVel, mj_rne(0)

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct MujocoKernel {
  std::shared_ptr<const peers::MujocoObjects> objects;  // owns the model
  std::shared_ptr<mjModel> own_model;                   // a modified copy, if any
  const mjModel* m = nullptr;
  std::unique_ptr<mjData, DataDeleter> d;
  std::vector<mjtNum> out, out2;  // results, MuJoCo's layout
};

}  // namespace

std::vector<Kernel> mujoco_kernels(const RobotEntry& robot, std::shared_ptr<const States> st) {
  auto objects = std::make_shared<const peers::MujocoObjects>(peers::load_mujoco(describe(robot)));
  const mjModel* model = objects->model;
  const int nv = model->nv;
  // The tool, or a tree's named frame: the body of that URDF link.
  const int tool =
      robot.is_tree() ? mj_name2id(model, mjOBJ_BODY, robot.frame.c_str()) : objects->tool;
  if (tool < 0) throw std::runtime_error("MuJoCo: no body " + robot.frame);
  const Index& dof_index = objects->dof_index;
  if (model->nq != nv) throw std::runtime_error("MuJoCo: expected only hinge/slide joints");

  // The states in MuJoCo's order: q by qpos address, qd and qdd by dof address.
  struct MujocoStates {
    std::vector<mjtNum> q, qd, qdd;
  };
  auto ms = std::make_shared<MujocoStates>();
  for (int s = 0; s < st->count; ++s) {
    const Eigen::VectorXd q = permuted(st->q_at(s), objects->qpos_index);
    const Eigen::VectorXd qd = permuted(st->qd_at(s), dof_index);
    const Eigen::VectorXd qdd = permuted(st->qdd_at(s), dof_index);
    ms->q.insert(ms->q.end(), q.data(), q.data() + nv);
    ms->qd.insert(ms->qd.end(), qd.data(), qd.data() + nv);
    ms->qdd.insert(ms->qdd.end(), qdd.data(), qdd.data() + nv);
  }
  const auto kernel = [&](std::size_t out_size, std::size_t out2_size, bool without_gravity) {
    auto k = std::make_shared<MujocoKernel>();
    k->objects = objects;
    k->m = model;
    if (without_gravity) {
      k->own_model.reset(mj_copyModel(nullptr, model), ModelDeleter());
      k->own_model->opt.gravity[0] = k->own_model->opt.gravity[1] = 0.0;
      k->own_model->opt.gravity[2] = 0.0;
      k->m = k->own_model.get();
    }
    k->d.reset(mj_makeData(k->m));
    k->out.resize(out_size);
    k->out2.resize(out2_size);
    return k;
  };
  const auto set_state = [ms, nv](mjData* d, int s, bool velocity, bool acceleration) {
    mju_copy(d->qpos, ms->q.data() + s * nv, nv);
    if (velocity) mju_copy(d->qvel, ms->qd.data() + s * nv, nv);
    if (acceleration) mju_copy(d->qacc, ms->qdd.data() + s * nv, nv);
  };
  const auto dense_back = [dof_index, nv](const std::vector<mjtNum>& dense) {
    return matrix_back(
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            dense.data(), nv, nv),
        dof_index);
  };

  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    if (wanted(robot, quantity))
      out.push_back(make_kernel(robot.name, quantity, "MuJoCo", st, call, read));
  };
  {
    auto k = kernel(nv, 0, false);
    add(
        "inverse_dynamics",
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, true, true);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_comVel(k->m, d);
          mj_rne(k->m, d, 1, k->out.data());
          escape(k->out.data());
        },
        [k, dof_index, objects, st](int s) {
          return Eigen::MatrixXd(vector_back(k->out.data(), dof_index) +
                                 peer_friction(*objects->owner, *st, s));
        });
  }
  {
    auto k = kernel(nv * nv, 0, false);
    add(
        "mass_matrix",
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, false, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_crb(k->m, d);
          mj_fullM(k->m, k->out.data(), d->qM);
          escape(k->out.data());
        },
        [k, dense_back] { return dense_back(k->out); });
  }
  {
    auto k = kernel(nv, 0, false);
    add(
        "gravity",
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, false, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_rne(k->m, d, 0, k->out.data());
          escape(k->out.data());
        },
        [k, dof_index] { return vector_back(k->out.data(), dof_index); });
  }
  for (const bool with_gravity : {false, true}) {
    auto k = kernel(nv, 0, !with_gravity);
    add(
        with_gravity ? "nonlinear_effects" : "coriolis_vector",
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, true, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_comVel(k->m, d);
          mj_rne(k->m, d, 0, k->out.data());
          escape(k->out.data());
        },
        [k, dof_index] { return vector_back(k->out.data(), dof_index); });
  }
  {
    auto k = kernel(nv * nv, nv, false);
    add(
        "mass_matrix_and_nonlinear_effects",
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, true, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_crb(k->m, d);
          mj_fullM(k->m, k->out.data(), d->qM);
          mj_comVel(k->m, d);
          mj_rne(k->m, d, 0, k->out2.data());
          escape(k->out.data());
          escape(k->out2.data());
        },
        [k, dense_back, dof_index] {
          return side_by_side(dense_back(k->out), vector_back(k->out2.data(), dof_index));
        });
  }
  {
    // mj_forward with the torques as qfrc_applied (the states' qdd): qacc, the whole pipeline a
    // MuJoCo user calls for forward dynamics.
    auto k = kernel(0, 0, false);
    add(
        "forward_dynamics",
        [k, set_state, ms, nv](int s) {
          mjData* d = k->d.get();
          set_state(d, s, true, false);
          mju_copy(d->qfrc_applied, ms->qdd.data() + s * nv, nv);
          mj_forward(k->m, d);
          escape(d->qacc);
        },
        [k, dof_index] { return vector_back(k->d->qacc, dof_index); });
  }
  {
    // M^-1: M factored (mj_crb, mj_factorM), then mj_solveM on the identity's nv columns.
    auto k = kernel(nv * nv, nv * nv, false);
    for (int i = 0; i < nv; ++i) k->out2[i * nv + i] = 1.0;
    add(
        "inverse_mass_matrix",
        [k, set_state, nv](int s) {
          mjData* d = k->d.get();
          set_state(d, s, false, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_crb(k->m, d);
          mj_factorM(k->m, d);
          mj_solveM(k->m, d, k->out.data(), k->out2.data(), nv);
          escape(k->out.data());
        },
        [k, dense_back] { return dense_back(k->out); });
  }
  {
    // mjd_transitionFD (centred differences of one Euler step in qpos, qvel and the applied
    // forces): MuJoCo 2.2's derivatives of its dynamics, the nearest to dqdd/d(q, qd, tau).
    // Timing only: the derivative of a step, not of qacc.
    auto k = kernel(4 * nv * nv, 0, false);
    add(
        "forward_dynamics_derivatives",
        [k, set_state, ms, nv](int s) {
          mjData* d = k->d.get();
          set_state(d, s, true, false);
          mju_copy(d->qfrc_applied, ms->qdd.data() + s * nv, nv);
          mjd_transitionFD(k->m, d, 1e-6, 1, k->out.data(), nullptr, nullptr, nullptr);
          escape(k->out.data());
        },
        [] { return Eigen::MatrixXd(); });
  }
  {
    // mj_jacBody: the tool body's origin, linear and angular parts as 3 x nv row-major blocks.
    auto k = kernel(3 * nv, 3 * nv, false);
    add(
        jacobian_quantity(robot),
        [k, set_state, tool](int s) {
          mjData* d = k->d.get();
          set_state(d, s, false, false);
          mj_kinematics(k->m, d);
          mj_comPos(k->m, d);
          mj_jacBody(k->m, d, k->out.data(), k->out2.data(), tool);
          escape(k->out.data());
          escape(k->out2.data());
        },
        [k, dof_index, nv] {
          Eigen::MatrixXd j(6, nv);
          for (int i = 0; i < nv; ++i)
            for (int row = 0; row < 3; ++row) {
              j(row, i) = k->out[row * nv + dof_index[i]];
              j(row + 3, i) = k->out2[row * nv + dof_index[i]];
            }
          return j;
        });
  }
  {
    auto k = kernel(0, 0, false);
    add(
        pose_quantity(robot),
        [k, set_state](int s) {
          mjData* d = k->d.get();
          set_state(d, s, false, false);
          mj_kinematics(k->m, d);
          escape(d->xpos);
        },
        [k, tool] {
          const mjData* d = k->d.get();
          Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
          for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col) pose(row, col) = d->xmat[9 * tool + 3 * row + col];
            pose(row, 3) = d->xpos[3 * tool + row];
          }
          return pose;
        });
  }
  return out;
}

}  // namespace bench
