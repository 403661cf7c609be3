// Time-series CSV of a simulation, one row per output sample, SI units, radians:
//   t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,constraint_error
// (theta*_d = setpoints; energy = kinetic energy, J; constraint_error = loop-closure
// residual |g(q4)|, m). Numbers are printed in the shortest form that reads back to the
// same double (15, 16 or 17 significant digits), so a CSV is exact and deterministic.
#pragma once

#include "fivebar/simulation.hpp"

#include <string>

namespace fivebar {

extern const char* const kCsvHeader;  // the header line above, without newline

// Shortest %.{15,16,17}g text that parses back to v exactly ("nan"/"inf" never occur
// in simulation output, but are printed as such).
std::string formatCsvNumber(double v);

// Appends one row (with '\n') for the outputs of a state.
void appendCsvRow(std::string& out, const Outputs& o);

}  // namespace fivebar
