// At most one line per key every `period` seconds, so that a fault repeating at 10 Hz logs once in
// a while and no fault hides another (ROS-free).
#pragma once

#include <chrono>
#include <map>
#include <string>

namespace aabb_body_filter
{
class Throttle
{
public:
  explicit Throttle(double period_s) : period_(period_s) {}

  // `text` when the key's last line was long enough ago (or never), else "".
  std::string operator()(const std::string& key, const std::string& text)
  {
    const auto now = std::chrono::steady_clock::now();
    const auto it = last_.find(key);
    if (it != last_.end() && now - it->second < period_)
      return "";
    last_[key] = now;
    return text;
  }
  void clear() { last_.clear(); }

private:
  std::chrono::duration<double> period_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace aabb_body_filter
