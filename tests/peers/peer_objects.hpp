// The library objects behind the peers, for code that must call MuJoCo, DART and KDL directly on
// the very models the cross-check validated: bench/peer_bench times them. Each load_* builds the
// same peer as make_*_peer (every convention difference neutralized, see the comment at the top
// of peer_crosscheck_test.cpp) and hands out what it loaded; `owner` keeps it alive.
#pragma once

#include <mujoco/mujoco.h>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <memory>
#include <vector>

#include "peer.hpp"

namespace peers {

/// The peer's mjModel (URDF patched and without shapes, inertias re-diagonalized, armature,
/// damping, friction and stiffness zeroed, gravity (0, 0, -9.81)). `owner` keeps it alive; make
/// your own mjData.
struct MujocoObjects {
  std::unique_ptr<Peer> owner;
  const mjModel* model = nullptr;
  std::vector<int> qpos_index, dof_index;  ///< MuJoCo's addresses of dyngen's joint i
  int tool = -1;                           ///< body id of dyngen's tool frame
};

/// The peer's Skeleton (welded root, massless links massless, every joint a FORCE joint, no
/// damping, springs or friction, gravity (0, 0, -9.81)).
struct DartObjects {
  std::unique_ptr<Peer> owner;
  dart::dynamics::SkeletonPtr skeleton;
  std::vector<int> dof_index;  ///< DART's index of dyngen's joint i
  dart::dynamics::BodyNode* tool = nullptr;
};

/// The peer's Tree (kdl_parser's construction, inertias in link frames, no joint inertia) and,
/// for a serial robot, its root -> tip Chain. KDL's solvers keep a reference to them: `owner`
/// must outlive them.
struct KdlObjects {
  std::unique_ptr<Peer> owner;
  const KDL::Tree* tree = nullptr;
  std::vector<int> tree_index;        ///< the tree's q_nr of dyngen's joint i
  const KDL::Chain* chain = nullptr;  ///< null when the tree branches
  std::vector<int> kdl_index;         ///< the chain's index of dyngen's joint i (empty without one)
};

/// The gravitational acceleration KDL's solvers get in tests/peers (the URDF's, dyngen's).
KDL::Vector kdl_gravity();

MujocoObjects load_mujoco(const Robot& robot);
DartObjects load_dart(const Robot& robot);
KdlObjects load_kdl(const Robot& robot);

}  // namespace peers
