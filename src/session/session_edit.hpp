// Session::edit, the one place an edit is validated, recorded for undo and committed
// (session.hpp); shared by the session's files (session.cpp, session_rrr.cpp).
#pragma once

#include "session/session.hpp"

#include <utility>

namespace fivebar {

template <class F>
bool Session::edit(const char* label, EditKind kind, const char* refusal, F&& change) {
  Document d = doc_;
  ScenarioRun r = run_;
  const Check c = change(d, r);
  if (!c.ok) {
    post(std::string(refusal) + c.message, Severity::Error);
    return false;
  }
  if (d == doc_ && r == run_) return true;  // nothing changed: no undo step
  if (!(gestureOpen_ && gestureRecorded_)) {
    undo_.push({label, kind, doc_, run_, runId_, lessonProgress()});
    redo_.clear();
    gestureRecorded_ = gestureOpen_;
  } else {
    undo_.raiseNewestKind(kind);
  }
  const bool detached = doc_.lessonAttached && !d.lessonAttached && d.lesson == doc_.lesson;
  commit(std::move(d), std::move(r), kind);
  if (detached) post(kLessonDetachedNote, Severity::Warning);
  return true;
}

}  // namespace fivebar
