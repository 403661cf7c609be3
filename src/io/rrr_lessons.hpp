// The 3-RRR's lessons (issue 16, "Lessons carried over"): the paper's Section IV experiments
// on the planar 3-RRR, as complete scenarios ("robot": "3-RRR", with a "lab" object) with a
// LIVE CHECK, in the five-bar's lesson design (lessons.hpp: the same Lesson struct, ids stable,
// the same LessonCheck text rules). Its own catalogue, beside the five-bar's lessons(): the
// lab session runs only the five-bar yet, so the Lessons tab and Session wire these later.
//
//   id                         check (turns true when …)
//   rrr-a-serial-force         leg 1 stretched, a force along it through C1: after the force
//                              |τ| < kLessonZeroTorque and |θ − θd| < kLessonReturnTol
//   rrr-b-parallel-held        parallel singularity, a force through O (where the three distal
//                              bars meet): τ within kLessonTorqueLineTol of the affine set
//                              {τ : τ = Bᵀλ, Aᵀλ = w} (eq. 16 generalised) and θ back at θd
//   rrr-c-parallel-unbalanced  the same force moved kRrrLessonOffLine off O: |τ| grew over each
//                              of the last two kRrrLessonGrowthWindow windows, θd not reached
//   rrr-d-units                the home pose, kinematic: σmin/σmax of A_h = A diag(1, 1, 1/L)
//                              is ≥ kLessonRegularProximity at the L in use and below it at
//                              5 mm or 1 m (looks near-singular), while det A is the same
//
// Nothing is hard-coded that the core computes: the singular poses are vertices of the core's
// workspace slice (rrr/slices.hpp, φ = 0: the serial arc of leg 1 stretched, the parallel curve
// of working modes + + +) nearest the home position, resolved by the core's IK; O and the torque
// set come from solveStatics (rrr/kinetostatics.hpp) at the setpoint's pose and the current
// wrench; the proximities from computeKinetostatics with each L.
//
// Use (headless, tests; the UI later):
//   const Lesson* l = findRrrLesson("rrr-b-parallel-held");
//   RrrLessonWatch watch(*l);
//   each sample: LessonCheck c = watch.update(model, state);   // as LessonWatch (lessons.hpp)
#pragma once

#include "io/lessons.hpp"

#include "fivebar/rrr/kinematics.hpp"
#include "fivebar/rrr/simulation.hpp"

#include <string>
#include <vector>

namespace fivebar {

// The 3-RRR catalogue, built once on first use, in display order (a, b, c, d).
const std::vector<Lesson>& rrrLessons();
const Lesson* findRrrLesson(const std::string& id);
// Both catalogues: the five-bar's lessons() then rrrLessons(). For `lessons` and --lesson.
std::vector<const Lesson*> allLessons();
const Lesson* findAnyLesson(const std::string& id);
std::string allLessonIds();  // "fig2a-regular, …, rrr-d-units"

// Thresholds of the 3-RRR checks beyond lessons.hpp's (shared with the tests).
constexpr double kRrrLessonGrowthWindow = 10.0;  // s of simulated time per growth window (c)
constexpr double kRrrLessonTransient = 10.0;     // s after the force before (c) is judged
constexpr double kRrrLessonHistoryDt = 0.5;      // s between remembered |τ| samples (c)
constexpr double kRrrLessonOffLine = 0.02;       // m, (c): the force's line misses O by this
constexpr double kRrrUnitsShortL = 0.005;        // m, (d): the ends of the lab's L slider
constexpr double kRrrUnitsLongL = 1.0;           // m
constexpr double kRrrDetASameTol = 1e-12;        // relative, (d): "det A does not change"

class RrrLessonWatch {
 public:
  RrrLessonWatch() = default;
  explicit RrrLessonWatch(const Lesson& lesson);

  // Feeds the current 3-RRR simulation and returns the check. `shownPose`: the pose the lab
  // shows (the dragged one in the kinematics tabs); nullptr = the simulated pose. `L`: the
  // characteristic length the lab uses, m; ≤ 0 = the lesson scenario's.
  LessonCheck update(const rrr::Model& m, const rrr::State& s, const rrr::Pose* shownPose = nullptr,
                     double L = 0.0);
  void reset();

  const Lesson* lesson() const { return lesson_; }
  std::size_t heapBytes() const { return history_.capacity() * sizeof(Sample); }  // the undo stack's measure

 private:
  struct Sample {
    double t = 0.0;
    double tau = 0.0;  // |τ|, N·m
  };
  const Lesson* lesson_ = nullptr;
  bool started_ = false;
  double lastT_ = 0.0;
  std::vector<Sample> history_;  // (c): |τ| every kRrrLessonHistoryDt after the force
};

}  // namespace fivebar
