// Private: a bounded multi-producer queue that never blocks the producer. When
// full it drops the oldest entry (the newest state matters most) and reports it.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

namespace svs::datalink::detail {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {}

  // Returns the entry dropped to make room, if any.
  std::optional<T> push(T value) {
    std::optional<T> dropped;
    {
      std::lock_guard lock(mutex_);
      if (q_.size() >= capacity_) {
        dropped = std::move(q_.front());
        q_.pop_front();
      }
      q_.push_back(std::move(value));
    }
    cv_.notify_one();
    return dropped;
  }

  // Waits up to `timeout` for an entry; nullopt on timeout or when closed and empty.
  std::optional<T> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return !q_.empty() || closed_; });
    if (q_.empty()) return std::nullopt;
    T v = std::move(q_.front());
    q_.pop_front();
    return v;
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return q_.size();
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<T> q_;
  bool closed_ = false;
};

}  // namespace svs::datalink::detail
