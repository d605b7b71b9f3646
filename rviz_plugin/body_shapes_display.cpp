#include "rviz_plugin/body_shapes_display.hpp"

#include <pluginlib/class_list_macros.hpp>

#include "ros_glue/conversions.hpp"

namespace aabb_body_filter
{
Drawing BodyShapesDisplay::draw(const BodyShapes& msg) const
{
  const std::vector<PosedShape> shapes = bodyShapesOf(msg);
  Drawing drawing{bodyShapesProblem(msg.header.frame_id, shapes), {}, QString("%1 shapes").arg(shapes.size())};
  if (!drawing.problem.empty())
    return drawing;
  for (const BoxPart& part : partsOf(shapes))  // the parts as the filters test them
  {
    const Eigen::Isometry3d pose = part.part_from_box.inverse();
    const Eigen::Quaterniond q(pose.linear());
    PlacedShape s;
    s.position = Ogre::Vector3(pose.translation().x(), pose.translation().y(), pose.translation().z());
    s.orientation = Ogre::Quaternion(q.w(), q.x(), q.y(), q.z());
    s.kind = part.shape;
    s.min = Ogre::Vector3(part.min.x(), part.min.y(), part.min.z());
    s.size = Ogre::Vector3(part.max.x() - part.min.x(), part.max.y() - part.min.y(), part.max.z() - part.min.z());
    s.radius = float(part.radius);
    s.length = float(part.max.z() - part.min.z());
    drawing.boxes.push_back(s);
  }
  for (std::size_t i = 0; i < shapes.size(); ++i)  // hulls: their triangles
    for (const Eigen::Vector3d& v : shapes[i].vertices)
      drawing.boxes[i].vertices.emplace_back(v.x(), v.y(), v.z());
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (const auto& t : shapes[i].triangles)
      drawing.boxes[i].triangles.insert(drawing.boxes[i].triangles.end(), t.begin(), t.end());
  return drawing;
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::BodyShapesDisplay, rviz::Display)
