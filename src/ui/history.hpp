// Bounded ring buffers for the time plots and the joint-plane trace (ImPlot's
// ScrollingBuffer idea): memory stays flat however long the simulation runs.
// Two policies when full: Overwrite drops the oldest element (a scrolling window);
// Decimate keeps the whole run — it drops every other stored element (halving the time
// resolution of everything stored) and from then on keeps one push in 2, 4, 8, … — so the
// start of a 500 s run is still there at the end, at a coarser but uniform spacing.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fivebar::ui {

enum class RingPolicy { Overwrite, Decimate };

// The storage grows with the pushes up to the capacity (not allocated and zeroed up front:
// the lab's rings hold ~9 MB, which cost the web app's start-up a memset and memory growth).
template <class T>
class Ring {
 public:
  explicit Ring(std::size_t capacity, RingPolicy policy = RingPolicy::Overwrite)
      : capacity_(policy == RingPolicy::Decimate ? std::max<std::size_t>(2, capacity + capacity % 2) : capacity),
        policy_(policy) {}
  void push(const T& v) {
    if (policy_ == RingPolicy::Decimate) {
      // Stored: the pushes 0, stride, 2·stride, … (push counter n). Full at a store: the stored
      // pushes are 0 … (capacity−1)·stride and this one is capacity·stride, a multiple of
      // 2·stride (the capacity is even), so keeping every other element continues the spacing.
      const std::size_t n = pushes_++;
      if (n % stride_ != 0) { latest_ = v; hasLatest_ = true; return; }
      hasLatest_ = false;
      if (size_ == capacity_) halve();
    }
    if (size_ < data_.size()) {             // room in the storage (after a clear)
      data_[(start_ + size_) % data_.size()] = v;
      ++size_;
    } else if (data_.size() < capacity_) {  // growing: start_ is 0 until the first wrap
      if (data_.size() == data_.capacity()) data_.reserve(std::min(capacity_, 2 * data_.size() + 64));
      data_.push_back(v);
      ++size_;
    } else {                                // full: overwrite the oldest
      data_[start_] = v;
      start_ = (start_ + 1) % data_.size();
    }
  }
  void clear() {
    start_ = size_ = 0;
    stride_ = 1;
    pushes_ = 0;
    hasLatest_ = false;
  }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  // Decimate: one stored element per `stride()` pushes (1 until the first halving).
  std::size_t stride() const { return stride_; }
  // Decimate: the newest push when it was not stored (so a plot can end at "now").
  const T* latestUnstored() const { return hasLatest_ ? &latest_ : nullptr; }
  // i-th oldest element, 0 ≤ i < size().
  const T& operator[](std::size_t i) const { return data_[(start_ + i) % data_.size()]; }
  const T& back() const { return (*this)[size_ - 1]; }

 private:
  // Keeps elements 0, 2, 4, … in order at the front of the storage; doubles the stride.
  void halve() {
    std::vector<T> kept;
    kept.reserve(size_ / 2 + 1);
    for (std::size_t i = 0; i < size_; i += 2) kept.push_back((*this)[i]);
    std::copy(kept.begin(), kept.end(), data_.begin());
    start_ = 0;
    size_ = kept.size();
    stride_ *= 2;
  }

  std::vector<T> data_;
  std::size_t capacity_ = 0;
  RingPolicy policy_ = RingPolicy::Overwrite;
  std::size_t start_ = 0, size_ = 0;
  std::size_t stride_ = 1, pushes_ = 0;
  T latest_{};
  bool hasLatest_ = false;
};

// One sample of the plots of Fig. 2b.
struct PlotSample {
  double t = 0.0;             // s
  double thetaD[2] = {0, 0};  // setpoints, rad
  double theta[2] = {0, 0};   // rad
  double tau[2] = {0, 0};     // N·m
  double force[2] = {0, 0};   // external force at P, N (its changes are the plots' event markers)
};

constexpr std::size_t kPlotCapacity = 12000;  // samples: 120 s at the 10 ms plot period, then decimated
constexpr std::size_t kTraceCapacity = 4000;  // joint-plane trace points
constexpr double kPlotPeriod = 0.01;          // s of simulated time between samples
constexpr std::size_t kCsvCapacity = 60000;   // exported samples: the last 600 s at 10 ms

}  // namespace fivebar::ui
