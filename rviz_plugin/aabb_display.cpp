#include "aabb_display.h"

#include <OgreSceneNode.h>
#include <pluginlib/class_list_macros.hpp>
#include <rviz/frame_manager.h>

#include "../src/ros_glue/conversions.h"
#include "aabb_visual.h"
#include "box_appearance.h"

namespace aabb_body_filter
{
AabbDisplay::AabbDisplay() : appearance_(new BoxAppearance(this, this, SLOT(updateAppearance()))) {}

AabbDisplay::~AabbDisplay() = default;

void AabbDisplay::onInitialize()
{
  MFDClass::onInitialize();
  visual_.reset(new AabbVisual(context_->getSceneManager(), scene_node_));
  visual_->setVisible(false);
  updateAppearance();
  // A box whose frame tf cannot place is dropped by the filter: stop drawing the last one too.
  // The signal may come from tf's thread; Ogre is touched only in the GUI thread.
  tf_filter_->registerFailureCallback([this](const aabb_body_filter::AABB::ConstPtr&, tf2_ros::FilterFailureReason) {
    QMetaObject::invokeMethod(this, "hideBox", Qt::QueuedConnection);
  });
}

void AabbDisplay::hideBox()
{
  if (visual_)
    visual_->setVisible(false);
  context_->queueRender();
}

void AabbDisplay::reset()
{
  MFDClass::reset();
  if (visual_)
    visual_->setVisible(false);
}

void AabbDisplay::updateAppearance()
{
  if (!visual_)
    return;
  appearance_->applyTo(*visual_);
  context_->queueRender();
}

void AabbDisplay::processMessage(const aabb_body_filter::AABB::ConstPtr& msg)
{
  const std::string problem = aabbProblem(*msg);
  if (!problem.empty())
  {
    setStatus(rviz::StatusProperty::Error, "AABB", QString("Invalid AABB: %1").arg(problem.c_str()));
    visual_->setVisible(false);
    return;
  }
  Ogre::Vector3 position;
  Ogre::Quaternion orientation;
  if (!context_->getFrameManager()->getTransform(msg->header, position, orientation))
  {
    setStatus(rviz::StatusProperty::Error, "Transform",
              QString("No transform from [%1] to [%2]").arg(msg->header.frame_id.c_str(), qPrintable(fixed_frame_)));
    visual_->setVisible(false);
    return;
  }
  setStatus(rviz::StatusProperty::Ok, "AABB",
            QString("size %1 x %2 x %3 m").arg(msg->aabb_size.x).arg(msg->aabb_size.y).arg(msg->aabb_size.z));
  visual_->setFramePose(position, orientation);
  visual_->setBox(Ogre::Vector3(msg->aabb_min.x, msg->aabb_min.y, msg->aabb_min.z),
                  Ogre::Vector3(msg->aabb_size.x, msg->aabb_size.y, msg->aabb_size.z));
  visual_->setVisible(true);
}

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::AabbDisplay, rviz::Display)
