// The recursive formulations of the dynamics as straight-line programs with named intermediates
// (the form that keeps a 7-joint arm's code small), built with spatial_algebra.hpp:
//  * inverse dynamics by the recursive Newton-Euler algorithm in link frames with the rotors of
//    Siciliano et al., *Robotics*, Sec. 7.5.2 (eqs. (7.107)-(7.114) in spatial-vector form: the
//    rotor of joint i adds the moment
//    k_ri I_mi (qdd_i z_mi + qd_i omega_{i-1} x z_mi) to link i-1 and k_ri I_mi z_mi^T
//    omegadot_{i-1} + k_ri^2 I_mi qdd_i to tau_i);
//  * B(q) by the composite-rigid-body algorithm;
//  * C(q, qd) = 1/2 (Bdot + M - M^T) with M_ij = d(B qd)_i / dq_j, which is exactly the matrix of
//    the Christoffel symbols of the first kind (c_ij = sum_k c_ijk qd_k), by differentiating the
//    CRBA program.
#pragma once

#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/program_differentiator.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// tau (without friction) for joint velocities `qd` and accelerations `qdd` (expressions over the
/// program's inputs); `with_gravity` false drops g(q).
std::vector<GiNaC::ex> newton_euler(StraightLineProgram& program, const model::RobotModel& robot,
                                    const SymbolTable& symbols, const DynamicParameters& parameters,
                                    const std::vector<GiNaC::ex>& qd,
                                    const std::vector<GiNaC::ex>& qdd, bool with_gravity);

/// The same torques by the classical link-frame recursion of Sec. 7.5.2 (eqs. (7.107)-(7.114)):
/// angular velocity and acceleration and the acceleration of each frame origin, bodies in
/// first-moment form (F = m a_o + omegadot x h + omega x (omega x h), N = I_o omegadot +
/// omega x I_o omega + h x a_o). It never needs link velocities, so it is usually cheaper than
/// the spatial form.
std::vector<GiNaC::ex> newton_euler_classical(StraightLineProgram& program,
                                              const model::RobotModel& robot,
                                              const SymbolTable& symbols,
                                              const DynamicParameters& parameters,
                                              const std::vector<GiNaC::ex>& qd,
                                              const std::vector<GiNaC::ex>& qdd, bool with_gravity);

/// g(q) from composite first moments (Sec. 7.1.3: g_i = -z_i^T (sum over the links and rotors
/// beyond joint i of their gravity moments about the joint)): g^i = R_i^T g^{i-1}, the composite
/// mass and first moment of links i..n in frame i, and g_i = -S_i . (h_c x g^i; m_c g^i). No
/// velocities, so cheaper than Newton-Euler with qd = qdd = 0.
std::vector<GiNaC::ex> composite_gravity(StraightLineProgram& program,
                                         const model::RobotModel& robot, const SymbolTable& symbols,
                                         const DynamicParameters& parameters);

/// B(q), n x n row-major (both triangles filled with the same expressions).
std::vector<GiNaC::ex> composite_rigid_body(StraightLineProgram& program,
                                            const model::RobotModel& robot,
                                            const SymbolTable& symbols,
                                            const DynamicParameters& parameters);

/// C(q, qd), n x n row-major, Christoffel-consistent.
std::vector<GiNaC::ex> christoffel_coriolis(StraightLineProgram& program,
                                            const model::RobotModel& robot,
                                            const SymbolTable& symbols,
                                            const DynamicParameters& parameters);

/// The Christoffel symbols of the first kind (Sec. 7.2.1),
/// c_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i), n^3 entries at [(i n + j) n + k], from
/// the partial derivatives of the CRBA program; c_ikj is the same expression as c_ijk.
std::vector<GiNaC::ex> christoffel_symbols(StraightLineProgram& program,
                                           const model::RobotModel& robot,
                                           const SymbolTable& symbols,
                                           const DynamicParameters& parameters);

}  // namespace dyngen::symbolic
