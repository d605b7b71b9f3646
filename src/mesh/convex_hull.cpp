#include "convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace aabb_body_filter
{
namespace
{
// One qhull run over 3D points, freed on every path out.
class Qhull
{
public:
  Qhull(const std::vector<Eigen::Vector3d>& points, const std::string& options)
  {
    for (const Eigen::Vector3d& p : points)
      coords_.insert(coords_.end(), {p.x(), p.y(), p.z()});
    errors_ = std::tmpfile();
    qh_zero(&qh_, errors_);
    std::string command = "qhull " + options;
    // qhull keeps pointers into the coordinates: they live as long as this object
    status_ = qh_new_qhull(&qh_, 3, int(points.size()), coords_.data(), False, command.data(), nullptr, errors_);
  }
  ~Qhull()
  {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
    if (errors_)
      std::fclose(errors_);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;

  bool ok() const { return status_ == 0; }
  qhT* qh() { return &qh_; }

private:
  std::vector<coordT> coords_;
  qhT qh_;
  std::FILE* errors_ = nullptr;
  int status_ = -1;
};

std::vector<HullPlane> planesOf(Qhull& hull)
{
  std::vector<HullPlane> planes;
  qhT* qh = hull.qh();
  facetT* facet;
  FORALLfacets
  {
    if (facet->upperdelaunay)
      continue;
    // qhull's hyperplane: normal . p + offset = 0, outside where positive.
    planes.push_back({Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]), -facet->offset});
  }
  return planes;
}
}  // namespace

std::vector<HullPlane> hullPlanes(const std::vector<Eigen::Vector3d>& points, std::size_t max_planes)
{
  if (points.size() < 4)
    throw std::invalid_argument("the mesh has " + std::to_string(points.size()) +
                                " vertices: a convex hull needs 4 that are not in one plane");
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = (hi - lo).norm();
  std::vector<HullPlane> planes;
  // Merge facets whose centrums lie within `radius` of their neighbours' planes, wider each time.
  for (double radius = 0; planes.empty() || planes.size() > max_planes; radius = radius ? 2 * radius : 1e-4 * size)
  {
    char options[64] = "";
    if (radius > 0)
      std::snprintf(options, sizeof options, "C%g", radius);
    Qhull hull(points, options);
    if (!hull.ok())
      throw std::invalid_argument("the mesh's vertices span no volume (fewer than 4 that are not in one plane)");
    planes = planesOf(hull);
    if (radius > size)
      break;  // merging cannot go on; more planes than asked is still a hull
  }
  // Merged facets leave vertices slightly outside their planes: move each plane out over them all.
  for (HullPlane& plane : planes)
  {
    plane.normal.normalize();
    for (const Eigen::Vector3d& p : points)
      plane.offset = std::max(plane.offset, plane.normal.dot(p));
  }
  return planes;
}

Polytope polytopeOf(const std::vector<HullPlane>& planes, double padding)
{
  // The vertices: every point where three planes meet and that lies within all of them (the
  // planes are few, so the triples are checked one by one).
  std::vector<Eigen::Vector3d> corners;
  double scale = 1;
  for (const HullPlane& p : planes)
    scale = std::max(scale, std::abs(p.offset + padding));
  const double eps = 1e-9 * scale;
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j)
      for (std::size_t k = j + 1; k < planes.size(); ++k)
      {
        Eigen::Matrix3d n;
        n << planes[i].normal.transpose(), planes[j].normal.transpose(), planes[k].normal.transpose();
        if (std::abs(n.determinant()) < 1e-9)
          continue;
        const Eigen::Vector3d d(planes[i].offset + padding, planes[j].offset + padding, planes[k].offset + padding);
        const Eigen::Vector3d x = n.partialPivLu().solve(d);
        const bool inside = std::all_of(planes.begin(), planes.end(), [&](const HullPlane& p) {
          return p.normal.dot(x) <= p.offset + padding + eps;
        });
        if (inside && x.allFinite())
          corners.push_back(x);
      }
  if (corners.size() < 4)
    throw std::invalid_argument("the hull's planes bound no volume");
  Qhull hull(corners, "Qt");  // triangulated: every facet a triangle
  if (!hull.ok())
    throw std::invalid_argument("the hull's planes bound no volume");
  qhT* qh = hull.qh();
  Polytope out;
  vertexT* vertex;
  FORALLvertices
  {
    vertex->id = uint32_t(out.vertices.size());  // renumbered for the output
    out.vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]);
  }
  facetT* facet;
  FORALLfacets
  {
    std::array<uint32_t, 3> t{};
    int n = 0;
    vertexT** vertexp;
    FOREACHvertex_(facet->vertices)
    {
      if (n < 3)
        t[n] = vertex->id;
      ++n;
    }
    if (n != 3)
      continue;
    const Eigen::Vector3d a = out.vertices[t[0]], b = out.vertices[t[1]], c = out.vertices[t[2]];
    const Eigen::Vector3d outward(facet->normal[0], facet->normal[1], facet->normal[2]);
    if ((b - a).cross(c - a).dot(outward) < 0)
      std::swap(t[1], t[2]);
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace aabb_body_filter
