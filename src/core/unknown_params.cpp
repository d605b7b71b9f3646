#include "aabb_body_filter/unknown_params.hpp"

#include <algorithm>
#include <numeric>

namespace aabb_body_filter
{
namespace
{
// Levenshtein distance: insertions, deletions and substitutions.
std::size_t editDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::vector<std::string> unknownParameters(const std::vector<std::string>& known, const std::vector<std::string>& given)
{
  std::vector<std::string> out;
  for (const std::string& name : given)
  {
    if (std::find(known.begin(), known.end(), name) != known.end())
      continue;
    std::string line = "~" + name;
    const std::string* nearest = nullptr;
    std::size_t best = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const std::string& k : known)
    {
      const std::size_t d = editDistance(name, k);
      if (d < best)
        best = d, nearest = &k;
    }
    if (nearest)
      line += " (did you mean ~" + *nearest + "?)";
    out.push_back(line);
  }
  return out;
}

std::string unknownParametersLine(const std::vector<std::string>& unknown)
{
  std::string line;
  for (const std::string& u : unknown)
    line += (line.empty() ? "" : ", ") + u;
  return line.empty() ? "" : "unknown parameters, ignored: " + line;
}

}  // namespace aabb_body_filter
