// Time-series CSV of a simulation, one row per output sample, SI units, radians:
//   t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,constraint_error,control_limited
// (theta*_d = setpoints; energy = kinetic energy, J; constraint_error = loop-closure
// residual |g(q4)|, m; control_limited = controlLimitedCode below). Numbers are printed
// with the shortest digits that read back to the same double, laid out as %g, so a CSV is
// exact and deterministic (and the same text on native and web).
#pragma once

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

// Writes the rows of one CSV: appends one row (with '\n') for the outputs of a state. It
// remembers each column's last value and text, so a repeated value is not formatted again.
class CsvRowWriter {
 public:
  void append(std::string& out, const Outputs& o);

 private:
  static constexpr int kColumns = 17;  // the numeric ones; control_limited is a digit
  struct Cell {
    std::uint64_t bits = 0;
    int len = 0;  // 0: nothing cached yet
    char text[36];
  };
  Cell cells_[kColumns];
};

// One row on its own (no cache).
void appendCsvRow(std::string& out, const Outputs& o);

}  // namespace fivebar
