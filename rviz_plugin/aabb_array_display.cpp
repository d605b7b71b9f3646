#include "rviz_plugin/aabb_array_display.hpp"

#include <pluginlib/class_list_macros.hpp>

#include "ros_glue/conversions.hpp"

namespace aabb_body_filter
{
Drawing AabbArrayDisplay::draw(const AABBArray& msg) const
{
  Drawing drawing{linkBoxesProblem(msg.header.frame_id, linkBoxesOf(msg)), {},
                  QString("%1 link boxes").arg(msg.boxes.size())};
  for (const LinkAABB& b : msg.boxes)
  {
    const auto& p = b.pose.position;
    const auto& q = b.pose.orientation;
    PlacedShape box;
    box.position = Ogre::Vector3(p.x, p.y, p.z);
    box.orientation = Ogre::Quaternion(q.w, q.x, q.y, q.z);
    box.orientation.normalise();  // a unit quaternion to float precision (checked), exactly one here
    box.min = Ogre::Vector3(b.aabb_min.x, b.aabb_min.y, b.aabb_min.z);
    box.size = Ogre::Vector3(b.aabb_size.x, b.aabb_size.y, b.aabb_size.z);
    drawing.boxes.push_back(box);
  }
  return drawing;
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbArrayDisplay, rviz::Display)
