// fk / ik --scenario FILE.json: every kinematic solution of a scenario's design as one JSON
// object on stdout, for both robots (issue 15, "Contracts"):
//   fk → {"robot": R, "solutions": [{"pose": [...], "working": [...], "detA": a, "detB": b}, ...]}
//        for the design and initial.theta (five-bar: pose [x, y] and also "assembly");
//   ik → {"robot": R, "solutions": [{"working": [...], "theta": [...], "detA": a, "detB": b}, ...]}
//        every reachable branch for initial.pose (five-bar: initial.P).
// Angles in (−π, π]; det A, det B of the constraint form of eq. (10), factor 2 included. Both
// robots run through ParallelMechanism<N>. Exit 0 ok, 1 bad input (message on stderr),
// 2 bad command line.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace fivebar {

// `command` is "fk" or "ik"; args are the words after it.
int runKinematicsCommand(const std::string& command, const std::vector<std::string>& args, std::ostream& out,
                         std::ostream& err);

}  // namespace fivebar
