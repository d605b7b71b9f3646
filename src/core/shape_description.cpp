#include <cstdio>

#include "aabb_body_filter/part_shape.hpp"
#include "part_kinds.hpp"

namespace aabb_body_filter
{
using namespace part_kinds;

namespace
{
std::string knownPrimitives()
{
  std::string text;
  const auto& values = EnumNames<PartShape>::values;
  for (std::size_t i = 0; i < std::size(values); ++i)
  {
    const char* sep = i == 0 ? "" : i + 1 == std::size(values) ? " or " : ", ";
    text += sep + std::string(values[i].second) + " (" + std::to_string(primitiveOf(values[i].first)) + ")";
  }
  return text;
}

// The hull's own rules, beyond what its planes say.
std::string hullProblem(const ShapeDescription& s)
{
  if (s.vertices.size() < 4)
    return "a hull of " + std::to_string(s.vertices.size()) + " vertices (at least 4 that are not in one plane)";
  double scale = 0;
  for (const Eigen::Vector3d& v : s.vertices)
  {
    if (!v.allFinite())
      return "a hull vertex is not finite";
    scale = std::max(scale, v.cwiseAbs().maxCoeff());
  }
  for (const auto& t : s.triangles)
    for (uint32_t i : t)
      if (i >= s.vertices.size())
        return "a hull triangle names vertex " + std::to_string(i) + " of " + std::to_string(s.vertices.size());
  const std::vector<Eigen::Vector4d> planes = HullKind::planesOf(s);
  for (const Eigen::Vector4d& p : planes)
    for (const Eigen::Vector3d& v : s.vertices)
      if (p.head<3>().dot(v) > p[3] + 1e-6 * std::max(scale, 1.0))
        return "the hull is not convex or its triangles do not face outward";
  return "";
}
}  // namespace

std::optional<PartShape> shapeOfPrimitive(uint8_t type)
{
  for (const auto& [shape, name] : EnumNames<PartShape>::values)
    if (primitiveOf(shape) == type)
      return shape;
  return std::nullopt;
}

uint8_t primitiveOf(PartShape shape) { return withKind(shape, [](auto k) { return decltype(k)::kPrimitive; }); }

std::string descriptionProblem(const ShapeDescription& s)
{
  const std::optional<PartShape> shape = shapeOfPrimitive(s.type);
  if (!shape)
    return "shape type " + std::to_string(s.type) + " is no " + knownPrimitives();
  const std::size_t wanted = withKind(*shape, [](auto kind) { return decltype(kind)::kDimensions; });
  if (s.dimensions.size() < wanted)
    return "needs " + std::to_string(wanted) + " dimensions, got " + std::to_string(s.dimensions.size());
  const bool flat_allowed = *shape == PartShape::Box;  // a flat box is a box (inclusive bounds)
  for (std::size_t i = 0; i < wanted; ++i)
  {
    const double d = s.dimensions[i];
    char text[96];
    std::snprintf(text, sizeof text, "dimension %zu is %g: it must be finite and above 0%s", i, d,
                  flat_allowed ? " or 0" : "");
    if (!std::isfinite(d) || d < 0 || (!flat_allowed && d == 0))
      return text;
  }
  if (*shape == PartShape::Hull)
  {
    const std::string hull = hullProblem(s);
    if (!hull.empty())
      return hull;
  }
  return shapeRuleProblem(partOf(s));
}

BoxPart partOf(const ShapeDescription& s)
{
  BoxPart part;
  part.shape = shapeOfPrimitive(s.type).value_or(PartShape::Box);
  withKind(part.shape, [&](auto kind) { decltype(kind)::describe(part, s); });
  return part;
}

}  // namespace aabb_body_filter
