// Parameters given that no table knows (ROS-free): a mistyped name is otherwise silently ignored.
#pragma once

#include <string>
#include <vector>

namespace aabb_body_filter
{
// Each name of `given` that `known` lacks, as "~name", followed by " (did you mean ~other?)" when a
// known name is a typo away (at most 2 edits, or a third of its length); in the order given.
std::vector<std::string> unknownParameters(const std::vector<std::string>& known, const std::vector<std::string>& given);

// The line a node logs for them: "unknown parameters, ignored: ~a (did you mean ~b?), ~c"; empty for none.
std::string unknownParametersLine(const std::vector<std::string>& unknown);

}  // namespace aabb_body_filter
