#pragma once
// The last few results of an expensive function, by key: the viewer renders a frame at a time and a
// sweep renders each point several times, so a scene's objects, a ray tracer's scene, its trees and
// its reference image are made once for all of them.

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

namespace gfxlab {

/// The `capacity` most recently made values, by string key (the key says everything the value was
/// made from). Safe to use from several threads; `make` runs outside the lock, so two threads asking
/// for the same new key may each make it once.
template <class Value>
class RecentCache {
 public:
  explicit RecentCache(std::size_t capacity) : capacity_(capacity) {}

  /// The value remembered for `key`, or `make()`'s (then remembered, the oldest forgotten).
  template <class Make>
  std::shared_ptr<const Value> get(const std::string& key, Make make) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (const Entry& e : entries_)
        if (e.key == key) return e.value;
    }
    auto value = std::make_shared<const Value>(make());
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_front({key, value});
    if (entries_.size() > capacity_) entries_.pop_back();
    return value;
  }

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const Value> value;
  };
  std::mutex mutex_;
  std::deque<Entry> entries_;  // most recent first
  std::size_t capacity_;
};

}  // namespace gfxlab
