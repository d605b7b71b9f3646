#include "rviz_plugin/aabb_display.hpp"

#include <pluginlib/class_list_macros.hpp>

#include "ros_glue/conversions.hpp"

namespace aabb_body_filter
{
Drawing AabbDisplay::draw(const AABB& msg) const
{
  const auto& s = msg.aabb_size;
  PlacedShape box;
  box.min = Ogre::Vector3(msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z);
  box.size = Ogre::Vector3(s.x, s.y, s.z);
  return Drawing{aabbProblem(msg), {box}, QString("size %1 x %2 x %3 m").arg(s.x).arg(s.y).arg(s.z)};
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbDisplay, rviz::Display)
