// An independent model of the five-bar in Simbody (Debian's libsimbody-dev 3.7), for
// scripts/validate.sh (issue 14). Only the scenario file and the initial configuration come
// from the project (the parser and the closed-form kinematics); the dynamics are Simbody's:
//   bodies      four uniform rods, mass mᵢ, length lᵢ, inertia about the pin m l²/3 (z)
//   mobilizers  MobilizedBody::Pin: ground→l1 at A1 (q = θ1), l1→l2 at B1 (q = α1 − θ1),
//               ground→l4 at A2 (q = θ2), l4→l3 at B2 (q = α2 − θ2)   (relative coordinates)
//   loop        Constraint::PointOnLine: the tip of l3 stays on the line through the tip
//               of l2 along z (2 equations: P via leg 1 = P via leg 2 in the plane)
//   friction    Force::MobilityLinearDamper at A1, B1, A2, B2; at P a custom torque pair
//               ∓c (ω2 − ω3) on bars l2 and l3
//   control     PI-D of eq. (11) as a Force::Custom on the two actuated mobilities, the
//               integrals ∫(θd − θ)dt as two Z states of the force subsystem; torque limits
//   force f     at the tip of l2 (P), held between events
//   integrator  RungeKuttaMersonIntegrator (error-controlled, 4th order with a 5-stage
//               error estimate), accuracy 1e-10 (--accuracy), constraint projection by Simbody
// Usage: fivebar_simbody --scenario FILE.json --csv OUT.csv [--accuracy A]
//   writes t,theta1,theta2,tau1,tau2,energy,constraint_error every output_dt.
// Computed torque is not modelled (it needs the model's own inverse): such a file exits 1.
// NEVER compile this file with -DNDEBUG: Debian's Simbody is built without it and the layout
// of SimTK::CacheEntryInfo depends on it (a client with -DNDEBUG segfaults in realizeTopology).
#include "fivebar/simulation.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"

#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

using SimTK::MobilizedBody;
using SimTK::Vec3;

struct Law {  // what changes at events, and the law's constants
  fivebar::ControlParams control;
  double setpoint[2] = {0, 0};
  double force[2] = {0, 0};
  double frictionP = 0.0;
};

class FiveBarForces : public SimTK::Force::Custom::Implementation {
 public:
  FiveBarForces(const SimTK::GeneralForceSubsystem& sub, const MobilizedBody& b1, const MobilizedBody& b2,
                const MobilizedBody& b3, const MobilizedBody& b4, double l2, Law* law)
      : sub_(sub), b1_(b1), b2_(b2), b3_(b3), b4_(b4), l2_(l2), law_(law) {}

  void realizeTopology(SimTK::State& s) const override { z_ = sub_.allocateZ(s, SimTK::Vector(2, 0.0)); }

  // τ of the PI-D law with limits at this state (rad, rad/s, rad·s).
  void torque(const SimTK::State& s, double tau[2]) const {
    const fivebar::ControlParams& c = law_->control;
    const double th[2] = {b1_.getOneQ(s, 0), b4_.getOneQ(s, 0)};
    const double w[2] = {b1_.getOneU(s, 0), b4_.getOneU(s, 0)};
    const SimTK::Vector& z = sub_.getZ(s);
    for (int i = 0; i < 2; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      if (c.type == fivebar::ControlType::None) {
        tau[i] = 0.0;
        continue;
      }
      tau[i] = c.P[k] * (law_->setpoint[i] - th[i]) + c.I[k] * z[z_ + i] - c.D[k] * w[i];
      if (c.torqueLimit[k] > 0.0) tau[i] = std::fmin(std::fmax(tau[i], -c.torqueLimit[k]), c.torqueLimit[k]);
    }
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector& mobilityForces) const override {
    double tau[2];
    torque(s, tau);
    b1_.applyOneMobilityForce(s, 0, tau[0], mobilityForces);
    b4_.applyOneMobilityForce(s, 0, tau[1], mobilityForces);
    // friction at P on the relative rate of bars l2 and l3 (absolute angular velocities)
    const double rel = b2_.getBodyAngularVelocity(s)[2] - b3_.getBodyAngularVelocity(s)[2];
    b2_.applyBodyTorque(s, Vec3(0, 0, -law_->frictionP * rel), bodyForces);
    b3_.applyBodyTorque(s, Vec3(0, 0, law_->frictionP * rel), bodyForces);
    b2_.applyForceToBodyPoint(s, Vec3(l2_, 0, 0), Vec3(law_->force[0], law_->force[1], 0), bodyForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

  void realizeAcceleration(const SimTK::State& s) const override {
    SimTK::Vector& zdot = sub_.updZDot(s);
    zdot[z_] = law_->setpoint[0] - b1_.getOneQ(s, 0);
    zdot[z_ + 1] = law_->setpoint[1] - b4_.getOneQ(s, 0);
  }

 private:
  const SimTK::GeneralForceSubsystem& sub_;
  MobilizedBody b1_, b2_, b3_, b4_;
  double l2_;
  Law* law_;
  mutable SimTK::ZIndex z_;
};

SimTK::Body::Rigid rod(double m, double l) {
  // com at l/2 on x; inertia about the pin (body origin): thin rod, m l²/3 about y and z
  const double i = m * l * l / 3.0;
  return SimTK::Body::Rigid(SimTK::MassProperties(m, Vec3(l / 2, 0, 0), SimTK::Inertia(Vec3(0, i, i))));
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenarioPath, csvPath;
  double accuracy = 1e-10;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) scenarioPath = argv[++i];
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) csvPath = argv[++i];
    else if (!std::strcmp(argv[i], "--accuracy") && i + 1 < argc) accuracy = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: fivebar_simbody --scenario FILE.json --csv OUT.csv [--accuracy A]\n");
      return 2;
    }
  }
  if (scenarioPath.empty() || csvPath.empty()) {
    std::fprintf(stderr, "usage: fivebar_simbody --scenario FILE.json --csv OUT.csv [--accuracy A]\n");
    return 2;
  }
  const fivebar::ScenarioParse p = fivebar::loadScenarioFile(scenarioPath);
  if (!p.ok) {
    std::fprintf(stderr, "fivebar_simbody: %s\n", p.message.c_str());
    return 1;
  }
  const fivebar::Scenario& sc = p.scenario;
  if (sc.model.control.type == fivebar::ControlType::ComputedTorque) {
    std::fprintf(stderr, "fivebar_simbody: computed torque is not modelled\n");
    return 1;
  }
  fivebar::ScenarioRun run;  // only for the initial configuration (closed-form kinematics)
  const fivebar::Check c = fivebar::startFromInitial(sc, run);
  if (!c.ok) {
    std::fprintf(stderr, "fivebar_simbody: %s\n", c.message.c_str());
    return 1;
  }
  const fivebar::Design& d = sc.model.design;
  const fivebar::DynamicsParams& dyn = sc.model.dynamics;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  matter.setShowDefaultGeometry(false);
  MobilizedBody::Pin bar1(matter.Ground(), SimTK::Transform(Vec3(0, 0, 0)), rod(dyn.mass[0], d.l1), SimTK::Transform());
  MobilizedBody::Pin bar2(bar1, SimTK::Transform(Vec3(d.l1, 0, 0)), rod(dyn.mass[1], d.l2), SimTK::Transform());
  MobilizedBody::Pin bar4(matter.Ground(), SimTK::Transform(Vec3(d.l5, 0, 0)), rod(dyn.mass[3], d.l4), SimTK::Transform());
  MobilizedBody::Pin bar3(bar4, SimTK::Transform(Vec3(d.l4, 0, 0)), rod(dyn.mass[2], d.l3), SimTK::Transform());
  SimTK::Constraint::PointOnLine loop(bar2, SimTK::UnitVec3(0, 0, 1), Vec3(d.l2, 0, 0), bar3, Vec3(d.l3, 0, 0));
  const fivebar::Friction& f = dyn.friction;
  SimTK::Force::MobilityLinearDamper(forces, bar1, SimTK::MobilizerUIndex(0), f.A1);
  SimTK::Force::MobilityLinearDamper(forces, bar2, SimTK::MobilizerUIndex(0), f.B1);
  SimTK::Force::MobilityLinearDamper(forces, bar4, SimTK::MobilizerUIndex(0), f.A2);
  SimTK::Force::MobilityLinearDamper(forces, bar3, SimTK::MobilizerUIndex(0), f.B2);
  Law law;
  law.control = sc.model.control;
  law.frictionP = f.P;
  law.setpoint[0] = run.state.setpoint.x();
  law.setpoint[1] = run.state.setpoint.y();
  FiveBarForces* impl = new FiveBarForces(forces, bar1, bar2, bar3, bar4, d.l2, &law);
  SimTK::Force::Custom custom(forces, impl);  // takes ownership of impl

  SimTK::State state = system.realizeTopology();
  const fivebar::Vec4& q = run.state.q;
  const fivebar::Vec4& qd = run.state.qd;
  using fivebar::kTheta1;
  using fivebar::kAlpha1;
  using fivebar::kAlpha2;
  using fivebar::kTheta2;
  bar1.setOneQ(state, 0, q[kTheta1]);
  bar2.setOneQ(state, 0, q[kAlpha1] - q[kTheta1]);
  bar4.setOneQ(state, 0, q[kTheta2]);
  bar3.setOneQ(state, 0, q[kAlpha2] - q[kTheta2]);
  bar1.setOneU(state, 0, qd[kTheta1]);
  bar2.setOneU(state, 0, qd[kAlpha1] - qd[kTheta1]);
  bar4.setOneU(state, 0, qd[kTheta2]);
  bar3.setOneU(state, 0, qd[kAlpha2] - qd[kTheta2]);

  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(state);

  std::FILE* out = std::fopen(csvPath.c_str(), "w");
  if (!out) {
    std::fprintf(stderr, "fivebar_simbody: cannot write %s\n", csvPath.c_str());
    return 1;
  }
  std::fprintf(out, "t,theta1,theta2,tau1,tau2,energy,constraint_error\n");
  const double dt = sc.model.dt;
  const std::int64_t total = std::llround(sc.duration / dt);
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(sc.outputDt / dt));
  std::size_t next = 0;
  std::int64_t n = 0;
  while (true) {
    bool changed = false;
    while (next < sc.events.size() && fivebar::eventStep(sc, sc.events[next]) <= n) {
      const fivebar::Event& e = sc.events[next++];
      if (e.hasSetpoint) { law.setpoint[0] = e.setpoint.x(); law.setpoint[1] = e.setpoint.y(); }
      if (e.hasForce) { law.force[0] = e.force.x(); law.force[1] = e.force.y(); }
      changed = true;
    }
    if (changed) ts.initialize(integ.getState());  // a step change: restart the integrator there
    const SimTK::State& s = integ.getState();
    if (n % every == 0) {
      system.realize(s, SimTK::Stage::Acceleration);
      double tau[2];
      impl->torque(s, tau);
      const Vec3 p2 = bar2.findStationLocationInGround(s, Vec3(d.l2, 0, 0));
      const Vec3 p3 = bar3.findStationLocationInGround(s, Vec3(d.l3, 0, 0));
      const double res = std::hypot(p2[0] - p3[0], p2[1] - p3[1]);
      std::fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<double>(n) * dt,
                   bar1.getOneQ(s, 0), bar4.getOneQ(s, 0), tau[0], tau[1], system.calcKineticEnergy(s), res);
    }
    if (n == total) break;
    // to the next output or event time, whichever comes first (events lie on the dt grid)
    std::int64_t target = (n / every + 1) * every;
    if (next < sc.events.size()) target = std::min(target, fivebar::eventStep(sc, sc.events[next]));
    target = std::min(target, total);
    ts.stepTo(static_cast<double>(target) * dt);
    n = target;
  }
  std::fclose(out);
  return 0;
}
