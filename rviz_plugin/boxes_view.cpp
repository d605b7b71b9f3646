#include "rviz_plugin/boxes_view.hpp"

#include <rviz/display.h>
#include <rviz/display_context.h>
#include <rviz/frame_manager.h>
#include <rviz/properties/bool_property.h>
#include <rviz/properties/color_property.h>
#include <rviz/properties/float_property.h>

#include "ros_glue/node_settings.hpp"
#include "rviz_plugin/shape_visual.hpp"

namespace aabb_body_filter
{
BoxesView::BoxesView(rviz::Display* display, const QString& what) : display_(display), what_(what)
{
  color_ = new rviz::ColorProperty("Color", QColor(kAabbRgb[0], kAabbRgb[1], kAabbRgb[2]),
                                   "Colour of the box and its edges.", display, SLOT(updateAppearance()), this);
  alpha_ = new rviz::FloatProperty("Alpha", kAabbAlpha, "Opacity of the box faces: 0 invisible, 1 opaque.", display,
                                   SLOT(updateAppearance()), this);
  alpha_->setMin(0.0);
  alpha_->setMax(1.0);
  edges_ = new rviz::BoolProperty("Show Edges", true, "Draw the 12 edges of each box as opaque lines.", display,
                                  SLOT(updateAppearance()), this);
}

BoxesView::~BoxesView() = default;

void BoxesView::attach(rviz::DisplayContext* context, Ogre::SceneNode* parent)
{
  context_ = context;
  parent_ = parent;
}

void BoxesView::show(const std_msgs::Header& header, const Drawing& drawing)
{
  if (!drawing.problem.empty())
  {
    display_->setStatus(rviz::StatusProperty::Error, what_,
                        QString("Invalid %1: %2").arg(what_, drawing.problem.c_str()));
    hide();
    return;
  }
  Ogre::Vector3 frame_position;
  Ogre::Quaternion frame_orientation;
  if (!context_->getFrameManager()->getTransform(header, frame_position, frame_orientation))
  {
    display_->setStatus(rviz::StatusProperty::Error, "Transform",
                        QString("No transform from [%1] to [%2]")
                            .arg(header.frame_id.c_str(), context_->getFrameManager()->getFixedFrame().c_str()));
    hide();
    return;
  }
  display_->setStatus(rviz::StatusProperty::Ok, what_, drawing.status);
  const std::vector<PlacedShape>& boxes = drawing.boxes;
  while (visuals_.size() < boxes.size())
  {
    visuals_.emplace_back(new ShapeVisual(context_->getSceneManager(), parent_));
    applyAppearance(*visuals_.back());
  }
  for (std::size_t i = 0; i < visuals_.size(); ++i)
  {
    ShapeVisual& visual = *visuals_[i];
    visual.setVisible(i < boxes.size());
    if (i >= boxes.size())
      continue;
    visual.setShape(boxes[i], frame_position, frame_orientation);
  }
}

void BoxesView::hide()
{
  for (auto& visual : visuals_)
    visual->setVisible(false);
  if (context_)
    context_->queueRender();
}

void BoxesView::clear() { visuals_.clear(); }

void BoxesView::updateAppearance()
{
  for (auto& visual : visuals_)
    applyAppearance(*visual);
  if (context_)
    context_->queueRender();
}

void BoxesView::applyAppearance(ShapeVisual& visual) const
{
  const QColor c = color_->getColor();
  visual.setColor(c.redF(), c.greenF(), c.blueF(), alpha_->getFloat());
  visual.setEdgesVisible(edges_->getBool());
}

}  // namespace aabb_body_filter
