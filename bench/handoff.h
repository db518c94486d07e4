// A bounded single-producer / single-consumer handoff of reusable slots, for overlapping work on
// the 2 cores (render on one thread, encode and write on another) without allocating per item.
//
// The producer takes a free slot, fills it and publishes it; the consumer takes published slots
// in order and releases them. Close() ends the stream: the consumer then drains what is left.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

namespace posebench::bench {

template <typename T>
class Handoff {
 public:
  explicit Handoff(int slots) : storage_(static_cast<std::size_t>(slots)) {
    for (T& t : storage_) free_.push_back(&t);
  }

  /// Blocks until a slot is free; nullptr once Abort() was called.
  T* AcquireFree() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !free_.empty() || aborted_; });
    if (aborted_) return nullptr;
    T* t = free_.front();
    free_.pop_front();
    return t;
  }

  void Publish(T* t) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(t);
    }
    changed_.notify_all();
  }

  /// Blocks until a slot is published; nullptr when closed (or aborted) and nothing is left.
  T* AcquireReady() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !ready_.empty() || closed_ || aborted_; });
    if (aborted_ || ready_.empty()) return nullptr;
    T* t = ready_.front();
    ready_.pop_front();
    return t;
  }

  void Release(T* t) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(t);
    }
    changed_.notify_all();
  }

  /// The producer is done.
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }

  /// The consumer failed: wake and stop the producer.
  void Abort() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      aborted_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::vector<T> storage_;
  std::deque<T*> free_, ready_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool closed_ = false;
  bool aborted_ = false;
};

}  // namespace posebench::bench
