#include "aabb_array_display.h"

#include <pluginlib/class_list_macros.hpp>

#include "../src/ros_glue/conversions.h"
#include "boxes_view.h"

namespace aabb_body_filter
{
AabbArrayDisplay::AabbArrayDisplay() : view_(new BoxesView(this, SLOT(updateAppearance()))) {}

AabbArrayDisplay::~AabbArrayDisplay() = default;

void AabbArrayDisplay::onInitialize()
{
  MFDClass::onInitialize();
  view_->attach(context_->getSceneManager(), scene_node_);
  // A message whose frame tf cannot place is dropped by the filter: stop drawing the last boxes too.
  // The signal may come from tf's thread; Ogre is touched only in the GUI thread.
  tf_filter_->registerFailureCallback([this](const aabb_body_filter::AABBArray::ConstPtr&, tf2_ros::FilterFailureReason) {
    QMetaObject::invokeMethod(this, "hideBoxes", Qt::QueuedConnection);
  });
}

void AabbArrayDisplay::hideBoxes()
{
  view_->hide();
  context_->queueRender();
}

void AabbArrayDisplay::reset()
{
  MFDClass::reset();
  view_->clear();
}

void AabbArrayDisplay::updateAppearance()
{
  view_->updateAppearance();
  context_->queueRender();
}

void AabbArrayDisplay::processMessage(const aabb_body_filter::AABBArray::ConstPtr& msg)
{
  std::vector<PlacedBox> boxes;
  for (const LinkAABB& b : msg->boxes)
  {
    const auto& p = b.pose.position;
    const auto& q = b.pose.orientation;
    PlacedBox box;
    box.position = Ogre::Vector3(p.x, p.y, p.z);
    box.orientation = Ogre::Quaternion(q.w, q.x, q.y, q.z);
    box.orientation.normalise();  // a unit quaternion to float precision (checked), exactly one here
    box.min = Ogre::Vector3(b.aabb_min.x, b.aabb_min.y, b.aabb_min.z);
    box.size = Ogre::Vector3(b.aabb_size.x, b.aabb_size.y, b.aabb_size.z);
    boxes.push_back(box);
  }
  view_->show(context_, msg->header, linkBoxesProblem(msg->header.frame_id, linkBoxesOf(*msg)), boxes, "AABBArray",
              QString("%1 link boxes").arg(msg->boxes.size()));
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbArrayDisplay, rviz::Display)
