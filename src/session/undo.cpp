// The bounded undo stack (undo.hpp).
#include "session/undo.hpp"

#include <utility>

namespace fivebar {

std::size_t entryBytes(const UndoEntry& e) {
  return sizeof(UndoEntry) + e.label.capacity() + e.document.lesson.capacity() +
         e.document.setup.lab.capacity() + e.document.setup.events.capacity() * sizeof(Event) +
         e.lesson.watch.heapBytes() + e.lesson.rrrWatch.heapBytes() + e.lesson.check.text.capacity();
}

void UndoStack::push(UndoEntry e) {
  bytes_ += entryBytes(e);
  entries_.push_back(std::move(e));
  while (entries_.size() > 1 && (entries_.size() > kUndoMaxEntries || bytes_ > kUndoMaxBytes)) {
    bytes_ -= entryBytes(entries_.front());
    entries_.pop_front();
  }
}

UndoEntry UndoStack::pop() {
  UndoEntry e = std::move(entries_.back());
  entries_.pop_back();
  bytes_ -= entryBytes(e);
  return e;
}

void UndoStack::clear() {
  entries_.clear();
  bytes_ = 0;
}

}  // namespace fivebar
