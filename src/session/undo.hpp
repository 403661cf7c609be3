// Undo and redo as whole snapshots (the memento pattern): before each edit the session
// pushes a copy of its document, its run and its lesson's progress; undo swaps the current
// ones with the newest copy.
// A document is a few KB, so bitwise-exact undo costs a copy, and the stack is bounded by
// count and by bytes (the oldest entries go first).
#pragma once

#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "io/scenario.hpp"
#include "session/document.hpp"

#include <cstddef>
#include <deque>
#include <string>

namespace fivebar {

// What an edit touches, which says what undo restores.
enum class EditKind {
  Setting,  // the document only (mode, speed): the run goes on untouched
  Live,     // the running experiment (setpoint, force, gains …): undo also restores the run
  Restart,  // the run restarts from the edited document (design, drags, lessons, loads)
};

// A lesson's check as it stood: its watch remembers what the run has shown so far (the first
// branch, a crossing and when, |τ| over time), which the restored moment alone cannot tell.
struct LessonProgress {
  LessonWatch watch;
  RrrLessonWatch rrrWatch;
  LessonCheck check;
};

struct UndoEntry {
  std::string label;   // what the edit was, for the status line ("design", "drag P", …)
  EditKind kind = EditKind::Setting;
  Document document;   // before the edit (after it, on the redo stack)
  ScenarioRun run;
  long runId = 0;      // which continuous run the snapshot was taken in (plots, session.hpp)
  LessonProgress lesson;  // with the run: undo to a moment after a crossing still knows it
};

constexpr std::size_t kUndoMaxEntries = 256;             // ≥ 200 edits (issue 11)
constexpr std::size_t kUndoMaxBytes = 32u * 1024u * 1024u;  // whole stack

class UndoStack {
 public:
  void push(UndoEntry e);   // drops the oldest beyond the bounds
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  std::size_t bytes() const { return bytes_; }
  UndoEntry pop();          // newest; precondition !empty()
  // A gesture records one entry for all its edits: a later edit that touches more (a mode
  // switch, then a design drag in the same gesture) raises the entry's kind, so that undo
  // restores the run with the document (EditKind's order: Setting < Live < Restart).
  void raiseNewestKind(EditKind k) {
    if (!entries_.empty() && static_cast<int>(k) > static_cast<int>(entries_.back().kind)) entries_.back().kind = k;
  }
  void clear();

 private:
  std::deque<UndoEntry> entries_;
  std::size_t bytes_ = 0;
};

// Memory held by an entry (the bound's measure).
std::size_t entryBytes(const UndoEntry& e);

}  // namespace fivebar
