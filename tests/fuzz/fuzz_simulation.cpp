// libFuzzer target: the simulation entry points with arbitrary parameters and events.
// checkModel must reject a bad model with a message; a rejected init leaves the state
// untouched; after every accepted step the state is finite, closed (checkState) and its
// outputs are finite; a failed step or setter leaves the state (and model) bit-identical.
#include "fuzz_input.hpp"

#include "fivebar/simulation.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>

namespace fivebar::fuzz {
namespace {

constexpr int kMaxOps = 256;  // events + steps per input (keeps one input ≲ 10 ms under ASan)

void checkOutputs(const Model& m, const State& s) {
  const Outputs o = observe(m, s);
  FUZZ_CHECK(finite(o.t) && finite(o.pose) && finite(o.theta) && finite(o.omega));
  FUZZ_CHECK(finite(o.pVelocity) && finite(o.setpoint) && finite(o.tau) && finite(o.force));
  FUZZ_CHECK(finite(o.energy) && o.energy >= 0.0);
  FUZZ_CHECK(finite(o.constraintError) && o.constraintError <= kStateClosureTol);
  FUZZ_CHECK(finite(o.detA) && finite(o.detB));
}

ControlParams readControl(Input& in) {
  ControlParams c;
  switch (in.byte() % 3) {
    case 0: c.type = ControlType::None; break;
    case 1: c.type = ControlType::Pid; break;
    default: c.type = ControlType::ComputedTorque; break;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    c.P[i] = in.real(0.0, 200.0);
    c.I[i] = in.real(0.0, 50.0);
    c.D[i] = in.real(0.0, 20.0);
    c.torqueLimit[i] = in.real(0.0, 20.0);
  }
  return c;
}

DynamicsParams readDynamics(Input& in) {
  DynamicsParams p;
  for (double& m : p.mass) m = in.real(0.0, 2.0);
  for (double* f : {&p.friction.A1, &p.friction.A2, &p.friction.B1, &p.friction.B2, &p.friction.P})
    *f = in.real(0.0, 0.01);
  return p;
}

void fuzzOne(Input& in) {
  Model m;
  m.design.l1 = in.real(0.05, 0.5);
  m.design.l2 = in.real(0.05, 0.5);
  m.design.l3 = in.real(0.05, 0.5);
  m.design.l4 = in.real(0.05, 0.5);
  m.design.l5 = in.real(0.0, 1.0);
  m.dynamics = readDynamics(in);
  m.control = readControl(in);
  m.dt = in.real(kMinDt, kMaxDt);
  const Check mc = checkModel(m);
  if (!mc.ok) {
    FUZZ_CHECK(!mc.message.empty());
    return;
  }

  State s;
  s.t = -1.0;  // a sentinel: a failed init must not touch the state
  const State untouched = s;
  const Check ic = (in.byte() & 1)
                       ? initStateFromAngles(m, in.vec2(-7.0, 7.0), in.sign(), in.vec2(-10.0, 10.0), s)
                       : initStateFromPoint(m, in.vec2(-1.0, 1.0), in.sign(), in.sign(), in.vec2(-10.0, 10.0), s);
  if (!ic.ok) {
    FUZZ_CHECK(!ic.message.empty());
    FUZZ_CHECK(s == untouched);
    return;
  }
  const Check cs0 = checkState(m, s);
  FUZZ_CHECK_MSG(cs0.ok, cs0.message);
  checkOutputs(m, s);

  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    const State before = s;
    const Model modelBefore = m;
    Check c;
    switch (in.byte() % 8) {
      case 0: c = setSetpoint(m, s, in.vec2(-7.0, 7.0)); break;
      case 1: c = setForce(m, s, in.vec2(-50.0, 50.0)); break;
      case 2: c = setControl(m, s, readControl(in)); break;
      case 3: c = setDynamics(m, s, readDynamics(in)); break;
      default: {  // a burst of steps
        const int n = 1 + in.byte() % 32;
        for (int i = 0; i < n; ++i) {
          const State prev = s;
          const StepResult r = step(m, s);
          if (!r.ok) {
            FUZZ_CHECK(r.reason[0] != '\0');
            FUZZ_CHECK(s == prev);
            return;
          }
          FUZZ_CHECK(s.step == prev.step + 1);
          const Check cs = checkState(m, s);
          FUZZ_CHECK_MSG(cs.ok, cs.message + " at step " + std::to_string(s.step) + ", |qd| = " +
                                    std::to_string(s.qd.norm()) + ", residual " +
                                    std::to_string(loopClosure(m.design, s.q).norm()) + ", |G qd| = " + std::to_string((constraintJacobian(m.design, s.q) * s.qd).norm() * 1e9) + "e-9 dt " + std::to_string(m.dt) + " type " + controlTypeName(m.control.type));
        }
        checkOutputs(m, s);
        continue;
      }
    }
    if (!c.ok) {
      FUZZ_CHECK(!c.message.empty());
      FUZZ_CHECK(s == before);
      FUZZ_CHECK(m.control == modelBefore.control && m.dynamics.mass == modelBefore.dynamics.mass);
    } else {
      FUZZ_CHECK(checkModel(m).ok);
      FUZZ_CHECK(finite(s.tau));
    }
  }
}

}  // namespace
}  // namespace fivebar::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fivebar::fuzz::Input in(data, size);
  fivebar::fuzz::fuzzOne(in);
  return 0;
}
