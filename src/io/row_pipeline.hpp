// The command line's two-stage pipeline (issue 14, end-to-end time): the simulation hands its
// output samples, in chunks, to a second thread that observes, formats and writes them, so on
// a two-core machine the stepping and the CSV text overlap instead of adding up.
//   RowPipeline<State> pipe([&](const std::vector<State>& chunk) { … format, write … });
//   runScenario(sc, [&](const Model&, const State& s) { pipe.push(s); });
//   pipe.finish();   // the last chunk, then the consumer has seen every item
// The consumer sees every item once, in order, from one thread at a time, so the output is
// byte for byte the one-thread loop's. Without threads (wasm, one core) it consumes in the
// caller's thread. Items are copied: the producer may change its state right after push().
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace fivebar {

template <class Item>
class RowPipeline {
 public:
  using Consume = std::function<void(const std::vector<Item>&)>;
  static constexpr std::size_t kChunk = 256;  // items per hand-over (~40 KB of State)

  explicit RowPipeline(Consume consume) : consume_(std::move(consume)) {
    filling_.reserve(kChunk);
#ifndef __EMSCRIPTEN__
    if (std::thread::hardware_concurrency() > 1) worker_ = std::thread([this] { run(); });
#endif
  }
  RowPipeline(const RowPipeline&) = delete;
  RowPipeline& operator=(const RowPipeline&) = delete;
  ~RowPipeline() { finish(); }

  void push(const Item& item) {
    filling_.push_back(item);
    if (filling_.size() >= kChunk) handOver();
  }

  // Consumes what is left and stops the consumer; push() must not be called after it.
  void finish() {
    if (finished_) return;
    finished_ = true;
    if (!worker_.joinable()) {
      if (!filling_.empty()) consume_(filling_);
      filling_.clear();
      return;
    }
    if (!filling_.empty()) handOver();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    ready_.notify_one();
    worker_.join();
  }

 private:
  // Gives the full chunk to the consumer (waits while it still holds the previous one).
  void handOver() {
    if (!worker_.joinable()) {
      consume_(filling_);
      filling_.clear();
      return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    free_.wait(lock, [this] { return pending_.empty(); });
    pending_.swap(filling_);
    lock.unlock();
    ready_.notify_one();
    filling_.clear();
    filling_.reserve(kChunk);
  }

  void run() {
    std::vector<Item> working;
    working.reserve(kChunk);
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait(lock, [this] { return !pending_.empty() || done_; });
      if (pending_.empty()) return;  // done, nothing left
      working.swap(pending_);
      lock.unlock();
      free_.notify_one();
      consume_(working);
      working.clear();
    }
  }

  Consume consume_;
  std::vector<Item> filling_;  // the producer's
  std::vector<Item> pending_;  // handed over, not yet taken (guarded by mutex_)
  std::mutex mutex_;
  std::condition_variable ready_, free_;
  bool done_ = false;          // guarded by mutex_
  bool finished_ = false;      // the producer's
  std::thread worker_;
};

}  // namespace fivebar
