// Messages lost before a callback, from the gaps in each publisher's header.seq (ROS-free).
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace aabb_body_filter
{
class SequenceGaps
{
public:
  // How many messages of `key` (a kind and a publisher) were lost before this one of header.seq
  // `seq`. A step back or one of more than kMaxGap is a restarted publisher, not lost messages.
  uint32_t lostBefore(const std::string& key, uint32_t seq)
  {
    const auto it = last_.find(key);
    const uint32_t step = it == last_.end() ? 1 : seq - it->second;  // modulo 2^32, as seq wraps
    last_[key] = seq;
    return step > 1 && step <= kMaxGap ? step - 1 : 0;
  }
  // The header.seq last seen of `key`.
  uint32_t last(const std::string& key) const { return last_.at(key); }
  void clear() { last_.clear(); }

  static constexpr uint32_t kMaxGap = 10'000;

private:
  std::map<std::string, uint32_t> last_;
};

}  // namespace aabb_body_filter
