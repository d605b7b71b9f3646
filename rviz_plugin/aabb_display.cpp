#include "aabb_display.h"

#include <pluginlib/class_list_macros.hpp>

#include "../src/ros_glue/conversions.h"
#include "boxes_view.h"

namespace aabb_body_filter
{
AabbDisplay::AabbDisplay() : view_(new BoxesView(this, SLOT(updateAppearance()))) {}

AabbDisplay::~AabbDisplay() = default;

void AabbDisplay::onInitialize()
{
  MFDClass::onInitialize();
  view_->attach(context_->getSceneManager(), scene_node_);
  // A message whose frame tf cannot place is dropped by the filter: stop drawing the last boxes too.
  // The signal may come from tf's thread; Ogre is touched only in the GUI thread.
  tf_filter_->registerFailureCallback([this](const aabb_body_filter::AABB::ConstPtr&, tf2_ros::FilterFailureReason) {
    QMetaObject::invokeMethod(this, "hideBoxes", Qt::QueuedConnection);
  });
}

void AabbDisplay::hideBoxes()
{
  view_->hide();
  context_->queueRender();
}

void AabbDisplay::reset()
{
  MFDClass::reset();
  view_->clear();
}

void AabbDisplay::updateAppearance()
{
  view_->updateAppearance();
  context_->queueRender();
}

void AabbDisplay::processMessage(const aabb_body_filter::AABB::ConstPtr& msg)
{
  const auto& s = msg->aabb_size;
  PlacedBox box;
  box.min = Ogre::Vector3(msg->aabb_min.x, msg->aabb_min.y, msg->aabb_min.z);
  box.size = Ogre::Vector3(s.x, s.y, s.z);
  view_->show(context_, msg->header, aabbProblem(*msg), {box}, "AABB",
              QString("size %1 x %2 x %3 m").arg(s.x).arg(s.y).arg(s.z));
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbDisplay, rviz::Display)
