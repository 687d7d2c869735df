#pragma once
// The robotic unicycle (seed, section 5.6; the original's scenarios/unicycle/dynamics_unicycle.m
// and augment_unicycle.m): a wheel rolling without slip on the floor, a frame pivoting about the
// wheel axle, and a turntable (flywheel) on top of the frame, driven by a wheel motor between
// wheel and frame and a turntable motor between frame and turntable.
//
// ODE state (12), in the order of dynamics_unicycle.m:
//   0 dtheta  roll rate           6 y      contact point, global y
//   1 dphi    yaw rate            7 theta  roll angle
//   2 dpsiw   wheel rate          8 phi    yaw angle (heading)
//   3 dpsif   pitch rate (frame)  9 psiw   wheel angle
//   4 dpsit   turntable rate     10 psif   pitch angle of the frame
//   5 x       contact point, global x    11 psit   turntable angle
// Controls (2): u = [ut, uw], the turntable motor torque and the wheel motor torque (the
// original's dynamics_unicycle(t, z, V, U) with V on the turntable, U on the wheel).
// No variable needs a sin/cos representation (the original's angi = []).
//
// Coordinates. Global frame i, j, k with k up. With d = (cos phi, sin phi, 0) the heading and
// n = k x d its left-hand normal, the wheel coordinate system (yaw phi about k, then roll theta
// about the heading) is
//   j_w = -d,   k_w = cos(theta) n - sin(theta) k   (the wheel axle),
//   i_w = -cos(theta) k - sin(theta) n              (wheel centre -> contact point),
// the frame coordinate system is the wheel's pitched by psif about k_f = k_w,
//   i_f = cos(psif) i_w + sin(psif) j_w,   j_f = -sin(psif) i_w + cos(psif) j_w,
// and the turntable's is i_t = k_f, j_t = j_f, k_t = -i_f (its spin axis points up the frame).
// theta = psif = 0 is upright; the wheel centre is at height r_w cos(theta), the frame's centre
// of mass r_f and the turntable's r = r_f + r_t further along -i_f. The yaw and wheel axes
// coincide at |theta| = pi/2 (wheel flat on the floor), where these coordinates are singular.
//
// Kinematics (seed 5.6.2-5.6.4):
//   Omega_w = dphi k + dtheta j_w             (the wheel coordinate system; also moves i_w, j_w)
//   w_w = Omega_w + dpsiw k_w,   w_f = Omega_w + dpsif k_f,   w_t = w_f + dpsit k_t
//   v_w = -w_w x r_w i_w                      (rolling without slip)
//   v_f = v_w - w_f x r_f i_f,   v_t = v_w + w_f x r k_t
//   h_w = A_w (w_w.i_w) i_w + A_w (w_w.j_w) j_w + C_w (w_w.k_w) k_w, and likewise
//   h_f with (A_f, B_f, C_f) on (i_f, j_f, k_f) and h_t with (A_t, A_t, C_t) on (i_t, j_t, k_t).
// Eliminating the internal forces leaves the five scalar equations (5.17)-(5.19), with the
// weights W_b = -m_b g k and the friction torque T = 0 (as in the original):
//   hdot_t . k_t = u_t                                                           (5.17)
//   Q_w . k_w = u_w                                                              (5.18)
//   hdot_w = r_w i_w x R + Q_w                                                   (5.19)
// where Q_w = -hdot_f - hdot_t - r_f i_f x (W_f + W_t - m_f vdot_f - m_t vdot_t)
//             - r_t i_f x (W_t - m_t vdot_t)      (the axle torque on the wheel) and
//       R   = m_w vdot_w + m_f vdot_f + m_t vdot_t - W_w - W_f - W_t   (the floor's reaction).
// All time derivatives are inertial and affine in the accelerations
// a = (ddtheta, ddphi, ddpsiw, ddpsif, ddpsit); each evaluation builds the vectors above with
// their time derivatives in global coordinates (forward-mode in time), reads the 5 x 5 system
// M(z) a = f(z, u) off the residuals at a = 0 and at unit accelerations, and solves it. The rest
// of dz is (seed 5.9-5.10) dx = r_w dpsiw cos(phi), dy = r_w dpsiw sin(phi) (the contact point
// moves along the heading at the wheel's rolling speed), d(angles) = rates.
//
// The original's equations. dynamics_unicycle.m (the reference vectors) has C_w in place of
// C_f in the frame's axial term of (5.18)-(5.19): its hdot_f is
//   A_f d(w_f.i_f)/dt i_f + B_f d(w_f.j_f)/dt j_f + C_w d(w_f.k_f)/dt k_f + w_f x h_f,
// with h_f (and so the gyroscopic term) still built with C_f. This matches all reference
// vectors to 1e-13, but the energy below is then not conserved. UnicycleModel::Original
// reproduces those equations, UnicycleModel::Physical (the default) uses C_f; the two agree
// when C_f = C_w.
//
// Energy: the kinetic energy sum_b (m_b |v_b|^2 + w_b.h_b) / 2 plus the potential energy
// g sum_b m_b height_b. Rolling does no work, so with zero torques it is conserved; in general
// dE/dt = uw (dpsiw - dpsif) + ut dpsit (the motors' power).
//
// Augmented variables (augment_unicycle.m), in this order:
//   dx, dy    velocity of the contact point in global coordinates (= dz(5), dz(6)),
//   xc, yc    position of the global origin relative to the contact point, in the unicycle's
//             coordinates (along d and n): (xc, yc) = -(x cos phi + y sin phi,
//                                                    -x sin phi + y cos phi),
//   dxc, dyc  their time derivatives: dxc = -r_w dpsiw + dphi yc, dyc = -dphi xc.
#include <span>
#include <string>
#include <vector>

#include "pilco/core/types.hpp"
#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/physical_parameters.hpp"

namespace pilco {

/// Physical constants of the unicycle, SI units (seed table 5.2). Gravity is 9.82 as in the
/// original's dynamics_unicycle.m (the table says 9.81); the reference vectors need 9.82.
struct UnicycleParams {
  double wheel_mass = 1.0;                 ///< m_w
  double wheel_radius = 0.225;             ///< r_w
  double wheel_inertia_axial = 0.0242;     ///< A_w, about i_w (and j_w)
  double wheel_inertia_spin = 0.0484;      ///< C_w, about the axle k_w
  double frame_mass = 23.5;                ///< m_f
  double frame_com_to_wheel = 0.54;        ///< r_f, frame centre of mass to wheel centre
  double frame_inertia_i = 0.4248;         ///< A_f, about i_f
  double frame_inertia_j = 0.4608;         ///< B_f, about j_f
  double frame_inertia_k = 0.8292;         ///< C_f, about k_f
  double turntable_mass = 10.0;            ///< m_t
  double turntable_to_frame_com = 0.27;    ///< r_t, frame centre of mass to turntable
  double turntable_inertia_axial = 1.3;    ///< A_t, about i_t (and j_t)
  double turntable_inertia_spin = 0.2;     ///< C_t, about the spin axis k_t
  double gravity = 9.82;                   ///< g
};

/// The parameters' names, meanings and bounds, declared once: the constructor checks them and
/// the scenario registry makes the plant block of them.
std::span<const PhysicalParameter<UnicycleParams>> unicycleParameters();
/// The plant type `unicycle` of scenario files, with its `equations` variant (physical,
/// original).
PhysicalPlantType<UnicycleParams> unicycleType();

/// Which equations of motion (see the header comment): the rigid-body model, or those of the
/// original dynamics_unicycle.m, which use C_w for C_f in one term and do not conserve energy.
enum class UnicycleModel { Physical, Original };

class Unicycle final : public Dynamics {
 public:
  /// Throws InvalidArgument naming the first parameter that is not positive and finite.
  explicit Unicycle(UnicycleParams p = {}, UnicycleModel model = UnicycleModel::Physical);

  [[nodiscard]] const UnicycleParams& params() const { return p_; }
  [[nodiscard]] UnicycleModel model() const { return model_; }

  [[nodiscard]] Index stateDim() const override { return 12; }
  [[nodiscard]] Index controlDim() const override { return 2; }
  [[nodiscard]] std::vector<std::string> stateNames() const override;
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }
  /// Only the physical model conserves its mechanical energy.
  [[nodiscard]] bool hasEnergy() const override { return model_ == UnicycleModel::Physical; }
  [[nodiscard]] std::vector<std::string> augmentedNames() const override;

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;
  [[nodiscard]] double doEnergy(const Eigen::Ref<const Vec>& z) const override;
  [[nodiscard]] Vec doAugment(const Eigen::Ref<const Vec>& z) const override;

  UnicycleParams p_;
  UnicycleModel model_;
};

}  // namespace pilco
