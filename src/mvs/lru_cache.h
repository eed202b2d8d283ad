#pragma once
// A small least-recently-used cache of loaded views (depth maps, images) for the dense steps, so
// that memory holds only what a reference view needs, not the survey.
#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>

#include "benthic/core/error.h"

namespace benthic {

template <typename Value>
class LruCache {
 public:
  using Loader = std::function<std::shared_ptr<const Value>(int)>;
  LruCache(Loader load, std::size_t capacity) : load_(std::move(load)), capacity_(capacity) {}

  // The value of `key`, loaded when it is not in the cache; a caller holding the pointer keeps
  // it alive after the cache drops it.
  std::shared_ptr<const Value> Get(int key) {
    const auto found = entries_.find(key);
    if (found != entries_.end()) {
      order_.remove(key);
      order_.push_front(key);
      return found->second;
    }
    std::shared_ptr<const Value> loaded = load_(key);
    Ensure(loaded != nullptr, "LruCache: the loader returned nothing");
    order_.push_front(key);
    entries_[key] = loaded;
    while (order_.size() > capacity_) {
      entries_.erase(order_.back());
      order_.pop_back();
    }
    return loaded;
  }

 private:
  Loader load_;
  std::size_t capacity_;
  std::list<int> order_;
  std::map<int, std::shared_ptr<const Value>> entries_;
};

}  // namespace benthic
