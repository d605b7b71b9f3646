// What the body displays share: the Color / Alpha / Show Edges properties, the parts of one
// message (boxes, cylinders, spheres, hulls) placed where tf puts the message's frame (the display's
// status saying why not), and the display itself (BoxesDisplay), which only says what a message holds.
#pragma once

#ifndef Q_MOC_RUN
#include <memory>
#include <string>
#include <vector>

#include <OgreQuaternion.h>
#include <OgreVector3.h>
#include <QObject>
#include <QString>
#include <rviz/message_filter_display.h>
#include <std_msgs/Header.h>

#include "rviz_plugin/shape_visual.hpp"
#endif

namespace rviz
{
class BoolProperty;
class ColorProperty;
class FloatProperty;
}  // namespace rviz

namespace aabb_body_filter
{
// What a display draws for one message: its parts, or why none (problem non-empty).
struct Drawing
{
  std::string problem;
  std::vector<PlacedShape> boxes;
  QString status;  // the status text when drawn
};

class BoxesView : public QObject
{
  Q_OBJECT
public:
  // Adds the properties to `display`; `what` names its status ("AABB", "AABBArray", "BodyShapes").
  BoxesView(rviz::Display* display, const QString& what);
  ~BoxesView() override;

  void attach(rviz::DisplayContext* context, Ogre::SceneNode* parent);
  // Draws the parts in header's frame, or hides them and sets the status to the error: the
  // drawing's problem or a missing transform.
  void show(const std_msgs::Header& header, const Drawing& drawing);
  void clear();

public Q_SLOTS:
  void hide();
  void updateAppearance();

private:
  void applyAppearance(ShapeVisual& visual) const;

  rviz::Display* display_;
  QString what_;
  rviz::ColorProperty* color_;
  rviz::FloatProperty* alpha_;
  rviz::BoolProperty* edges_;
  rviz::DisplayContext* context_ = nullptr;
  Ogre::SceneNode* parent_ = nullptr;
  std::vector<std::unique_ptr<ShapeVisual>> visuals_;
};

// An rviz display of a box message; a subclass says what one message draws.
template <typename Message>
class BoxesDisplay : public rviz::MessageFilterDisplay<Message>
{
public:
  explicit BoxesDisplay(const QString& what) : view_(new BoxesView(this, what)) {}

protected:
  virtual Drawing draw(const Message& msg) const = 0;

  void onInitialize() override
  {
    rviz::MessageFilterDisplay<Message>::onInitialize();
    view_->attach(this->context_, this->scene_node_);
    // A message whose frame tf cannot place is dropped by the filter: stop drawing the last boxes
    // too. The signal may come from tf's thread; Ogre is touched only in the GUI thread.
    this->tf_filter_->registerFailureCallback(
        [this](const typename Message::ConstPtr&, tf2_ros::FilterFailureReason) {
          QMetaObject::invokeMethod(view_.get(), "hide", Qt::QueuedConnection);
        });
  }

  void reset() override
  {
    rviz::MessageFilterDisplay<Message>::reset();
    view_->clear();
  }

private:
  void processMessage(const typename Message::ConstPtr& msg) override { view_->show(msg->header, draw(*msg)); }

  std::unique_ptr<BoxesView> view_;
};

}  // namespace aabb_body_filter
