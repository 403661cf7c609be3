// Time-series CSV of a simulation, one row per output sample, SI units, radians:
//   t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,constraint_error,control_limited
// (theta*_d = setpoints; energy = kinetic energy, J; constraint_error = loop-closure
// residual |g(q4)|, m; control_limited = controlLimitedCode below). Numbers are printed
// with the shortest digits that read back to the same double, laid out as %g, so a CSV is
// exact and deterministic (and the same text on native and web).
#pragma once

#include "fivebar/rrr/simulation.hpp"
#include "fivebar/simulation.hpp"

#include <cstdint>
#include <string>

namespace fivebar {

extern const char* const kCsvHeader;  // the header line above, without newline

// Shortest text that parses back to v exactly ("nan"/"inf" never occur in simulation
// output, but are printed as such).
std::string formatCsvNumber(double v);

// The control_limited column: 0 = the control law delivered exactly, +1 = a torque limit
// clipped τ, +2 = computed torque regularised near a parallel singularity (control.hpp).
int controlLimitedCode(const ControlStatus& c);

// One column's last value and its text, so a repeated value is not formatted again
// (setpoints and forces hold for long stretches: about a third of the formatting).
struct CsvCell {
  std::uint64_t bits = 0;
  int len = 0;  // 0: nothing cached yet
  char text[36];
};

// Writes the rows of one CSV: appends one row (with '\n') for the outputs of a state.
class CsvRowWriter {
 public:
  void append(std::string& out, const Outputs& o);

 private:
  static constexpr int kColumns = 17;  // the numeric ones; control_limited is a digit
  CsvCell cells_[kColumns];
};

// The 3-RRR's time series (issue 16), one row per output sample, SI units, radians:
//   t,theta1,theta2,theta3,theta1_d,theta2_d,theta3_d,omega1,omega2,omega3,x,y,phi,tau1,tau2,tau3,fx,fy,mz,detA,detB,energy,constraint_error
// (theta*_d setpoints; (x, y, phi) the platform frame; (fx, fy, mz) the wrench at its origin;
// detA, detB of the constraint form of rrr/kinematics.hpp), numbers as above.
extern const char* const kRrrCsvHeader;
class RrrCsvRowWriter {
 public:
  void append(std::string& out, const rrr::Outputs& o);

 private:
  static constexpr int kColumns = 23;
  CsvCell cells_[kColumns];
};

// One row on its own (no cache).
void appendCsvRow(std::string& out, const Outputs& o);

}  // namespace fivebar
