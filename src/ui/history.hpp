// Bounded ring buffers for the time plots and the joint-plane trace (ImPlot's
// ScrollingBuffer idea): memory stays flat however long the simulation runs.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fivebar::ui {

// The storage grows with the pushes up to the capacity (not allocated and zeroed up front:
// the lab's rings hold ~9 MB, which cost the web app's start-up a memset and memory growth).
template <class T>
class Ring {
 public:
  explicit Ring(std::size_t capacity) : capacity_(capacity) {}
  void push(const T& v) {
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
  void clear() { start_ = size_ = 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  // i-th oldest element, 0 ≤ i < size().
  const T& operator[](std::size_t i) const { return data_[(start_ + i) % data_.size()]; }
  const T& back() const { return (*this)[size_ - 1]; }

 private:
  std::vector<T> data_;
  std::size_t capacity_ = 0;
  std::size_t start_ = 0, size_ = 0;
};

// One sample of the plots of Fig. 2b.
struct PlotSample {
  double t = 0.0;             // s
  double thetaD[2] = {0, 0};  // setpoints, rad
  double theta[2] = {0, 0};   // rad
  double tau[2] = {0, 0};     // N·m
};

constexpr std::size_t kPlotCapacity = 12000;  // samples: 120 s at the 10 ms plot period
constexpr std::size_t kTraceCapacity = 4000;  // joint-plane trace points
constexpr double kPlotPeriod = 0.01;          // s of simulated time between samples
constexpr std::size_t kCsvCapacity = 60000;   // exported samples: the last 600 s at 10 ms

}  // namespace fivebar::ui
