#include "aabb_array_display.h"

#include <OgreSceneNode.h>
#include <pluginlib/class_list_macros.hpp>
#include <rviz/frame_manager.h>

#include "../src/ros_glue/conversions.h"
#include "aabb_visual.h"
#include "box_appearance.h"

namespace aabb_body_filter
{
AabbArrayDisplay::AabbArrayDisplay() : appearance_(new BoxAppearance(this, this, SLOT(updateAppearance()))) {}

AabbArrayDisplay::~AabbArrayDisplay() = default;

void AabbArrayDisplay::onInitialize()
{
  MFDClass::onInitialize();
  // As the AABB display: a message tf cannot place hides the boxes, in the GUI thread.
  tf_filter_->registerFailureCallback([this](const aabb_body_filter::AABBArray::ConstPtr&, tf2_ros::FilterFailureReason) {
    QMetaObject::invokeMethod(this, "hideBoxes", Qt::QueuedConnection);
  });
}

void AabbArrayDisplay::hideBoxes()
{
  for (auto& visual : visuals_)
    visual->setVisible(false);
  context_->queueRender();
}

void AabbArrayDisplay::reset()
{
  MFDClass::reset();
  visuals_.clear();
}

void AabbArrayDisplay::updateAppearance()
{
  for (auto& visual : visuals_)
    appearance_->applyTo(*visual);
  context_->queueRender();
}

void AabbArrayDisplay::processMessage(const aabb_body_filter::AABBArray::ConstPtr& msg)
{
  const std::string problem = linkBoxesProblem(msg->header.frame_id, linkBoxesOf(*msg));
  if (!problem.empty())
  {
    setStatus(rviz::StatusProperty::Error, "AABBArray", QString("Invalid per-link AABBs: %1").arg(problem.c_str()));
    hideBoxes();
    return;
  }
  Ogre::Vector3 frame_position;
  Ogre::Quaternion frame_orientation;
  if (!context_->getFrameManager()->getTransform(msg->header, frame_position, frame_orientation))
  {
    setStatus(rviz::StatusProperty::Error, "Transform",
              QString("No transform from [%1] to [%2]").arg(msg->header.frame_id.c_str(), qPrintable(fixed_frame_)));
    hideBoxes();
    return;
  }
  setStatus(rviz::StatusProperty::Ok, "AABBArray", QString("%1 link boxes").arg(msg->boxes.size()));
  while (visuals_.size() < msg->boxes.size())
  {
    visuals_.emplace_back(new AabbVisual(context_->getSceneManager(), scene_node_));
    appearance_->applyTo(*visuals_.back());
  }
  for (std::size_t i = 0; i < visuals_.size(); ++i)
  {
    AabbVisual& visual = *visuals_[i];
    if (i >= msg->boxes.size())
    {
      visual.setVisible(false);
      continue;
    }
    const LinkAABB& b = msg->boxes[i];
    const auto& p = b.pose.position;
    const auto& q = b.pose.orientation;
    Ogre::Quaternion link_orientation(q.w, q.x, q.y, q.z);
    link_orientation.normalise();
    visual.setFramePose(frame_position + frame_orientation * Ogre::Vector3(p.x, p.y, p.z),
                        frame_orientation * link_orientation);
    visual.setBox(Ogre::Vector3(b.aabb_min.x, b.aabb_min.y, b.aabb_min.z),
                  Ogre::Vector3(b.aabb_size.x, b.aabb_size.y, b.aabb_size.z));
    visual.setVisible(true);
  }
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbArrayDisplay, rviz::Display)
