#include "box_appearance.h"

#include <rviz/properties/bool_property.h>
#include <rviz/properties/color_property.h>
#include <rviz/properties/float_property.h>

#include "aabb_body_filter/node_settings.hpp"
#include "aabb_visual.h"

namespace aabb_body_filter
{
BoxAppearance::BoxAppearance(rviz::Property* parent, QObject* receiver, const char* slot)
{
  color_ = new rviz::ColorProperty("Color", QColor(kAabbRgb[0], kAabbRgb[1], kAabbRgb[2]),
                                   "Colour of the box and its edges.", parent, slot, receiver);
  alpha_ = new rviz::FloatProperty("Alpha", kAabbAlpha, "Opacity of the box faces: 0 invisible, 1 opaque.", parent,
                                   slot, receiver);
  alpha_->setMin(0.0);
  alpha_->setMax(1.0);
  edges_ = new rviz::BoolProperty("Show Edges", true, "Draw the 12 edges of the box as opaque lines.", parent, slot,
                                  receiver);
}

void BoxAppearance::applyTo(AabbVisual& visual) const
{
  const QColor c = color_->getColor();
  visual.setColor(c.redF(), c.greenF(), c.blueF(), alpha_->getFloat());
  visual.setEdgesVisible(edges_->getBool());
}

}  // namespace aabb_body_filter
