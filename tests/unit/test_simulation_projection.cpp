// Regression (found by the soak, tests/soak/soak.cpp): a step that moves too far for the
// position projection to converge must fail and leave the state unchanged, not return an
// open loop. Before the fix this step returned ok with a loop residual of 0.2 m.
// Computed torque near a parallel singularity, α̇1 ≈ 1010 rad/s at dt = 2 ms.
#include "fivebar/simulation.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace fivebar;

namespace {
constexpr double kClosureBound = 1e-10;  // m, the residual bound the simulation promises
}

TEST_CASE("a step whose projection does not converge fails and keeps the state") {
  Model m;
  m.design = {0x1.8edeca540e23ap-2, 0x1.c3c5ac46ba3p-4, 0x1.7bab3641bbc68p-3, 0x1.125503c5ffa4cp-3,
              0x1.183b0fad326cbp-1};
  m.dt = 0x1.0624dd2f1a9fcp-9;
  m.dynamics.mass = {0x1.edb5976302179p-1, 0x1.e597768990e3cp+0, 0x1.cb0800c97afafp-1, 0x1.7dd0a3dc7a251p+0};
  m.dynamics.friction = {0x1.9743bbff3c9fep-11, 0x1.8a7edb5581986p-17, 0x1.6dd014724c2c8p-10,
                         0x1.c5c1bebc4ba43p-10, 0x1.c2b630d674a27p-10};
  m.control.type = ControlType::ComputedTorque;
  m.control.P = {0x1.cd9be2ba1346fp+4, 0x1.9a3b8c9c87d18p+3};
  m.control.I = {0x1.ad9b9325bff14p-2, 0x1.e726d51365d2ap-1};
  m.control.D = {0x1.ddab599c6bf28p+1, 0x1.fe5d8912cf802p+1};
  REQUIRE(checkModel(m).ok);
  State s;
  s.q << 0x1.79db0d7e52d64p+2, 0x1.c6ad46161863dp+2, -0x1.cfe62d03eefafp+0, 0x1.0b0709dd48912p+1;
  s.qd << -0x1.3de34348e1795p+6, 0x1.f97ad132cf5ap+9, -0x1.55a26770b7b74p+9, -0x1.00c1e6a2ece3dp+8;
  s.integral = Vec2(0x1.94ddb211f53bep-5, -0x1.85d570893f08ap+0);
  s.setpoint = Vec2(-0x1.366b3c819c71p-1, 0x1.c89b1bfed300ep+1);
  s.step = 5554;
  s.t = static_cast<double>(s.step) * m.dt;
  REQUIRE(setForce(m, s, Vec2(0x1.9b6be64020888p+3, 0x1.33b6620ff5e2ap+4)).ok);  // also sets tau
  REQUIRE(loopClosure(m.design, s.q).norm() <= kClosureBound);

  const State before = s;
  const StepResult r = step(m, s);
  if (r.ok) {  // a better integrator may take this step: then the loop must be closed (the old
               // code returned ok here with a residual of 0.2 m)
    CHECK(loopClosure(m.design, s.q).norm() <= kClosureBound);
  } else {
    CHECK(std::string(r.reason).find("the step left the loop") == 0);
    CHECK(s == before);
  }
}

// Regression (found by tests/fuzz/fuzz_simulation.cpp): after a step with a large position
// correction the velocities must still satisfy G q̇ = 0 within checkState's tolerance. With
// one Newton step accepted up to a residual of 1e-9 of the bar lengths, G before that step
// left |G q̇| = 4.39e-8 > 1e-9 (1 + |q̇|) here (the paper's robot under PI-D, |q̇| ≈ 43 rad/s).
TEST_CASE("after a step with a large correction the velocities satisfy the constraints") {
  Model m;
  m.design = {0x1.999999999999ap-3, 0x1.999999999999ap-3, 0x1.999999999999ap-3, 0x1.999999999999ap-3,
              0x1.eb851eb851eb8p-2};
  m.dt = 0x1.062577c3f67ffp-10;
  m.dynamics.mass = {0x1.fffffffap-2, 0x1.fffffffap-2, 0x1.fff80801fff81p-2, 0x1.fffffffap-2};
  m.dynamics.friction = {0x1.0624dd1fbe76dp-11, 0x1.0624dd1fbe76dp-11, 0x1.0624dd1fbe76dp-11,
                         0x1.0624dd1fbe76dp-11, 0x1.0624dd1fbe76dp-11};
  m.control.type = ControlType::Pid;
  m.control.P = {0x1.3fffffed4p+3, 0x1.3fffffed4p+3};
  m.control.I = {0x1.ffffffa6p-1, 0x1.ffffffa6p-1};
  m.control.D = {0x1.fffffff6p+0, 0x1.fffffff6p+0};
  REQUIRE(checkModel(m).ok);
  State s;
  s.q << -0x1.2796ba5e2c201p+2, 0x1.2784a1a2dace4p-2, -0x1.e6afc8030083dp+1, 0x1.34bbe8070bb8cp+1;
  s.qd << 0x1.95b18bde60101p+4, -0x1.64b4f5f15c2c2p+4, 0x1.9451b9e9633b4p+4, 0x1.45c617e20d69fp+2;
  s.integral = Vec2(0x1.2e142ab6a8272p-1, 0x1.fdea4a20f7e73p-4);
  s.setpoint = Vec2(0x1.59ce075459cep+0, 0x1.d810624b58108p+1);
  s.force = Vec2(-0x1.c00000154p+2, 0x1.bffffffc40008p+2);
  s.tau = Vec2(0x1.324e3fdeaa6acp+3, 0x1.5a23b92ac06d8p+1);
  s.step = 81;
  s.t = 0x1.4bc76b9403f9fp-4;
  const Check before = checkState(m, s);
  INFO(before.message);
  REQUIRE(before.ok);
  REQUIRE(step(m, s).ok);
  const Check after = checkState(m, s);
  INFO(after.message);
  CHECK(after.ok);
  CHECK(loopClosure(m.design, s.q).norm() <= kClosureBound);
}
