#include "pilco/plant/unicycle.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "pilco/core/error.hpp"

namespace pilco {

namespace {

using Vec3 = Eigen::Vector3d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// A quantity together with its (inertial) time derivative. Propagating derivatives through
// the kinematics by the product rule gives accelerations and rates of change of angular
// momentum without writing out a single derivative by hand.
struct Scalar {
  double v;  // value
  double d;  // time derivative
};

struct Vector {
  Vec3 v;
  Vec3 d;
};

Scalar operator*(double s, Scalar a) { return {s * a.v, s * a.d}; }
Scalar jetCos(Scalar a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
Scalar jetSin(Scalar a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }

Vector operator+(const Vector& a, const Vector& b) { return {a.v + b.v, a.d + b.d}; }
Vector operator-(const Vector& a, const Vector& b) { return {a.v - b.v, a.d - b.d}; }
Vector operator-(const Vector& a) { return {-a.v, -a.d}; }
Vector operator*(Scalar s, const Vector& a) { return {s.v * a.v, s.d * a.v + s.v * a.d}; }
Vector operator*(double s, const Vector& a) { return {s * a.v, s * a.d}; }
Vector cross(const Vector& a, const Vector& b) {
  return {a.v.cross(b.v), a.d.cross(b.v) + a.v.cross(b.d)};
}
Scalar dot(const Vector& a, const Vector& b) {
  return {a.v.dot(b.v), a.d.dot(b.v) + a.v.dot(b.d)};
}

// Angular momentum of a body with principal moments (a, b, c) about the orthonormal axes
// (e1, e2, e3) that carry its inertia tensor.
Vector angularMomentum(const Vector& w, double a, double b, double c, const Vector& e1,
                       const Vector& e2, const Vector& e3) {
  return a * dot(w, e1) * e1 + b * dot(w, e2) * e2 + c * dot(w, e3) * e3;
}

// ODE state layout (see the header).
enum : Index { kDTheta, kDPhi, kDPsiW, kDPsiF, kDPsiT, kX, kY, kTheta, kPhi, kPsiW, kPsiF, kPsiT };
constexpr Index kRates = 5;
// Control layout.
constexpr Index kUt = 0;
constexpr Index kUw = 1;

// Positions, velocities and angular momenta of the three bodies at a state, with their time
// derivatives given the accelerations a (ordered as the rates).
struct Kinematics {
  Vector iw, jw, kw;   // wheel coordinate system
  Vector iF, jF, kF;   // frame coordinate system
  Vector it, jt, kt;   // turntable coordinate system
  Vector ww, wf, wt;   // angular velocities
  Vector vw, vf, vt;   // velocities of the centres of mass
  Vector hw, hf, ht;   // angular momenta about the centres of mass
};

Kinematics kinematics(const UnicycleParams& p, const Eigen::Ref<const Vec>& z, const Vec5& a) {
  const Scalar theta{z(kTheta), z(kDTheta)};
  const Scalar phi{z(kPhi), z(kDPhi)};
  const Scalar psif{z(kPsiF), z(kDPsiF)};
  const Scalar dtheta{z(kDTheta), a(0)};
  const Scalar dphi{z(kDPhi), a(1)};
  const Scalar dpsiw{z(kDPsiW), a(2)};
  const Scalar dpsif{z(kDPsiF), a(3)};
  const Scalar dpsit{z(kDPsiT), a(4)};

  const Scalar cphi = jetCos(phi), sphi = jetSin(phi);
  const Scalar cth = jetCos(theta), sth = jetSin(theta);
  const Scalar cf = jetCos(psif), sf = jetSin(psif);

  const Vector k{Vec3::UnitZ(), Vec3::Zero()};
  const Vector heading{Vec3(cphi.v, sphi.v, 0.0), Vec3(cphi.d, sphi.d, 0.0)};
  const Vector normal{Vec3(-sphi.v, cphi.v, 0.0), Vec3(-sphi.d, cphi.d, 0.0)};

  Kinematics q;
  q.jw = -heading;
  q.kw = cth * normal - sth * k;
  q.iw = -(cth * k) - sth * normal;
  q.iF = cf * q.iw + sf * q.jw;
  q.jF = sf * (-q.iw) + cf * q.jw;
  q.kF = q.kw;
  q.it = q.kF;
  q.jt = q.jF;
  q.kt = -q.iF;

  const Vector frameRate = dphi * k + dtheta * q.jw;  // Omega_w
  q.ww = frameRate + dpsiw * q.kw;
  q.wf = frameRate + dpsif * q.kF;
  q.wt = q.wf + dpsit * q.kt;

  const double r = p.frame_com_to_wheel + p.turntable_to_frame_com;
  q.vw = -(p.wheel_radius * cross(q.ww, q.iw));
  q.vf = q.vw - p.frame_com_to_wheel * cross(q.wf, q.iF);
  q.vt = q.vw + r * cross(q.wf, q.kt);

  q.hw = angularMomentum(q.ww, p.wheel_inertia_axial, p.wheel_inertia_axial,
                         p.wheel_inertia_spin, q.iw, q.jw, q.kw);
  q.hf = angularMomentum(q.wf, p.frame_inertia_i, p.frame_inertia_j, p.frame_inertia_k, q.iF,
                         q.jF, q.kF);
  q.ht = angularMomentum(q.wt, p.turntable_inertia_axial, p.turntable_inertia_axial,
                         p.turntable_inertia_spin, q.it, q.jt, q.kt);
  return q;
}

// The five equations of motion (5.17)-(5.19), written as residuals that vanish at the true
// accelerations a.
Vec5 residuals(const UnicycleParams& p, UnicycleModel model, const Eigen::Ref<const Vec>& z,
               const Eigen::Ref<const Vec>& u, const Vec5& a) {
  const Kinematics q = kinematics(p, z, a);
  Vec3 hfDot = q.hf.d;
  if (model == UnicycleModel::Original) {
    // The original's axial term C_w d(w_f.k_f)/dt k_f instead of C_f d(w_f.k_f)/dt k_f.
    hfDot += (p.wheel_inertia_spin - p.frame_inertia_k) * dot(q.wf, q.kF).d * q.kF.v;
  }
  const Vec3 down = -p.gravity * Vec3::UnitZ();
  const Vec3 weightW = p.wheel_mass * down;
  const Vec3 weightF = p.frame_mass * down;
  const Vec3 weightT = p.turntable_mass * down;
  const double mw = p.wheel_mass, mf = p.frame_mass, mt = p.turntable_mass;
  const Vec3& iw = q.iw.v;
  const Vec3& iF = q.iF.v;

  const Vec3 axleTorque =  // Q_w, the torque of the frame on the wheel
      -hfDot - q.ht.d -
      p.frame_com_to_wheel * iF.cross(weightF + weightT - mf * q.vf.d - mt * q.vt.d) -
      p.turntable_to_frame_com * iF.cross(weightT - mt * q.vt.d);
  const Vec3 reaction =  // R, the floor on the wheel
      mw * q.vw.d + mf * q.vf.d + mt * q.vt.d - weightW - weightF - weightT;

  Vec5 res;
  res(0) = q.ht.d.dot(q.kt.v) - u(kUt);                                          // (5.17)
  res(1) = axleTorque.dot(q.kw.v) - u(kUw);                                      // (5.18)
  res.tail<3>() = q.hw.d - p.wheel_radius * iw.cross(reaction) - axleTorque;     // (5.19)
  return res;
}

}  // namespace

std::span<const PhysicalParameter<UnicycleParams>> unicycleParameters() {
  static const PhysicalParameter<UnicycleParams> table[] = {
      {"wheel_mass", &UnicycleParams::wheel_mass, "wheel mass m_w [kg]", ParameterBound::Positive},
      {"wheel_radius", &UnicycleParams::wheel_radius, "wheel radius r_w [m]", ParameterBound::Positive},
      {"wheel_inertia_axial", &UnicycleParams::wheel_inertia_axial, "wheel moment of inertia A_w [kg m^2]", ParameterBound::Positive},
      {"wheel_inertia_spin", &UnicycleParams::wheel_inertia_spin, "wheel moment of inertia about the axle C_w [kg m^2]", ParameterBound::Positive},
      {"frame_mass", &UnicycleParams::frame_mass, "frame mass m_f [kg]", ParameterBound::Positive},
      {"frame_com_to_wheel", &UnicycleParams::frame_com_to_wheel, "frame centre of mass to wheel centre r_f [m]", ParameterBound::Positive},
      {"frame_inertia_i", &UnicycleParams::frame_inertia_i, "frame moment of inertia A_f [kg m^2]", ParameterBound::Positive},
      {"frame_inertia_j", &UnicycleParams::frame_inertia_j, "frame moment of inertia B_f [kg m^2]", ParameterBound::Positive},
      {"frame_inertia_k", &UnicycleParams::frame_inertia_k, "frame moment of inertia C_f [kg m^2]", ParameterBound::Positive},
      {"turntable_mass", &UnicycleParams::turntable_mass, "turntable mass m_t [kg]", ParameterBound::Positive},
      {"turntable_to_frame_com", &UnicycleParams::turntable_to_frame_com, "frame centre of mass to turntable r_t [m]", ParameterBound::Positive},
      {"turntable_inertia_axial", &UnicycleParams::turntable_inertia_axial, "turntable moment of inertia A_t [kg m^2]", ParameterBound::Positive},
      {"turntable_inertia_spin", &UnicycleParams::turntable_inertia_spin, "turntable moment of inertia about its axis C_t [kg m^2]", ParameterBound::Positive},
      {"gravity", &UnicycleParams::gravity, "acceleration of gravity [m/s^2]", ParameterBound::Positive}};
  return table;
}

PhysicalPlantType<UnicycleParams> unicycleType() {
  return {"unicycle",
          "robotic unicycle (wheel, frame, turntable) with turntable and wheel torques ut, uw; "
          "12 ODE states and 6 derived ones (seed, section 5.6)",
          unicycleParameters(),
          [](const UnicycleParams& p, const std::string& equations) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<Unicycle>(p, equations == "original" ? UnicycleModel::Original
                                                                          : UnicycleModel::Physical);
          },
          {"equations",
           "physical: the rigid-body equations (5.17)-(5.19), which conserve energy; original: as "
           "the original package's dynamics_unicycle.m, which uses the wheel's inertia C_w in place "
           "of the frame's C_f in one term of the frame's angular momentum",
           {"physical", "original"}}};
}

Unicycle::Unicycle(UnicycleParams p, UnicycleModel model) : p_(p), model_(model) {
  checkPhysicalParameters<UnicycleParams>(p_, unicycleParameters(), "Unicycle: parameter ");
  if (model_ != UnicycleModel::Physical && model_ != UnicycleModel::Original) {
    throw InvalidArgument("Unicycle: unknown model");
  }
}

std::vector<std::string> Unicycle::stateNames() const {
  return {"dtheta", "dphi", "dpsiw", "dpsif", "dpsit", "x",
          "y",      "theta", "phi",  "psiw",  "psif",  "psit"};
}

std::vector<std::string> Unicycle::augmentedNames() const {
  return {"dx", "dy", "dxc", "dyc", "xc", "yc"};
}

void Unicycle::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                            Eigen::Ref<Vec> dz) const {
  // The residuals are affine in the accelerations: res(a) = M a + res(0).
  const Vec5 offset = residuals(p_, model_, z, u, Vec5::Zero());
  Mat5 m;
  for (Index j = 0; j < kRates; ++j) {
    m.col(j) = residuals(p_, model_, z, u, Vec5::Unit(j)) - offset;
  }
  const Vec5 acc = m.partialPivLu().solve(-offset);

  dz.head<kRates>() = acc;
  const double speed = p_.wheel_radius * z(kDPsiW);
  dz(kX) = speed * std::cos(z(kPhi));
  dz(kY) = speed * std::sin(z(kPhi));
  dz.segment<kRates>(kTheta) = z.head<kRates>();
}

double Unicycle::doEnergy(const Eigen::Ref<const Vec>& z) const {
  const Kinematics q = kinematics(p_, z, Vec5::Zero());
  const double kinetic =
      0.5 * (p_.wheel_mass * q.vw.v.squaredNorm() + q.ww.v.dot(q.hw.v) +
             p_.frame_mass * q.vf.v.squaredNorm() + q.wf.v.dot(q.hf.v) +
             p_.turntable_mass * q.vt.v.squaredNorm() + q.wt.v.dot(q.ht.v));
  // Heights above the floor: the wheel centre sits at -r_w i_w from the contact point, the
  // frame's centre of mass and the turntable further along -i_f.
  const double r = p_.frame_com_to_wheel + p_.turntable_to_frame_com;
  const double up = -q.iF.v.z();
  const double wheel = -p_.wheel_radius * q.iw.v.z();
  const double frame = wheel + p_.frame_com_to_wheel * up;
  const double turntable = wheel + r * up;
  const double potential =
      p_.gravity *
      (p_.wheel_mass * wheel + p_.frame_mass * frame + p_.turntable_mass * turntable);
  return kinetic + potential;
}

Vec Unicycle::doAugment(const Eigen::Ref<const Vec>& z) const {
  const double c = std::cos(z(kPhi)), s = std::sin(z(kPhi));
  const double x = z(kX), y = z(kY);
  const double speed = p_.wheel_radius * z(kDPsiW);
  const double xc = -(c * x + s * y);
  const double yc = -(-s * x + c * y);
  Vec r(6);
  r << speed * c, speed * s,                            // dx, dy
      -speed + z(kDPhi) * yc, -z(kDPhi) * xc,            // dxc, dyc
      xc, yc;
  return r;
}

}  // namespace pilco
