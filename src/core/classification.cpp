// The status-line classification with hysteresis; the rule is in classification.hpp.
#include "fivebar/classification.hpp"

#include <cmath>

namespace fivebar {

namespace {
// On at ≤ tol; once on, off only above tol × hysteresis.
bool latch(bool on, double proximity, double tol) {
  if (!std::isfinite(proximity)) return true;
  return on ? proximity <= tol * kSingularHysteresis : proximity <= tol;
}
}  // namespace

Classification classify(const Kinetostatics& k, ClassifierState& state, double tol) {
  state.parallel = latch(state.parallel, k.parallelProximity, tol);
  state.serial = latch(state.serial, k.serialProximityMin, tol);
  Classification c;
  c.kind = state.parallel ? (state.serial ? SingularityKind::Both : SingularityKind::Parallel)
                          : (state.serial ? SingularityKind::Serial : SingularityKind::Regular);
  const bool finite = std::isfinite(k.parallelProximity) && std::isfinite(k.serialProximityMin);
  const double p = std::fmin(k.parallelProximity, k.serialProximityMin);
  c.proximity = finite ? std::fmax(0.0, std::fmin(1.0, p)) : 0.0;
  c.exact = k.kind != SingularityKind::Regular;
  return c;
}

}  // namespace fivebar
