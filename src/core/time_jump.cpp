#include "aabb_body_filter/time_jump.hpp"

namespace aabb_body_filter
{
namespace
{
// A step back smaller than this is two threads reading the clock in turn, not a jump.
constexpr int64_t kJumpBackNs = 100'000'000;
}  // namespace

int64_t TimeJumpWatch::observe(int64_t now_ns)
{
  if (now_ns <= 0)
    return 0;
  const int64_t back = latest_ ? *latest_ - now_ns : 0;
  if (!latest_ || now_ns > *latest_ || back > kJumpBackNs)
    latest_ = now_ns;
  return back > kJumpBackNs ? back : 0;
}

}  // namespace aabb_body_filter
