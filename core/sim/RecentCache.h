// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace oceanrl {

// The last few values built from one owner (a field, an obstacle set) and a key, shared by
// every caller that asks for the same pair while the owner lives: the mission's obstacle set
// and water route are built once, not once per environment or thread. Entries whose owner
// is gone are dropped. Thread-safe; a value is built outside the lock (it may read a file),
// so two threads may build the same one once each.
template <typename Owner, typename Key, typename Value, std::size_t kKept = 4>
class RecentCache {
 public:
  template <typename Make>
  std::shared_ptr<const Value> get(const std::shared_ptr<const Owner>& owner, const Key& key,
                                   Make&& make) {
    {
      const std::lock_guard lock(mutex_);
      for (auto it = entries_.begin(); it != entries_.end();) {
        if (it->owner.expired()) {
          it = entries_.erase(it);
          continue;
        }
        if (it->raw == owner.get() && it->key == key) return it->value;
        ++it;
      }
    }
    std::shared_ptr<const Value> value = make();
    const std::lock_guard lock(mutex_);
    entries_.push_back({owner.get(), owner, key, value});
    if (entries_.size() > kKept) entries_.erase(entries_.begin());
    return value;
  }

 private:
  struct Entry {
    const Owner* raw = nullptr;
    std::weak_ptr<const Owner> owner;
    Key key;
    std::shared_ptr<const Value> value;
  };
  std::mutex mutex_;
  std::vector<Entry> entries_;  // newest last
};

}  // namespace oceanrl
