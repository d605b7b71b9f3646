// The properties every box display of this package has (Color, Alpha, Show Edges) and applying them.
#pragma once

#include <QObject>

namespace rviz
{
class BoolProperty;
class ColorProperty;
class FloatProperty;
class Property;
}  // namespace rviz

namespace aabb_body_filter
{
class AabbVisual;

class BoxAppearance
{
public:
  // Adds the properties under `parent`; a change calls `slot` of `receiver`.
  BoxAppearance(rviz::Property* parent, QObject* receiver, const char* slot);
  void applyTo(AabbVisual& visual) const;

private:
  rviz::ColorProperty* color_;
  rviz::FloatProperty* alpha_;
  rviz::BoolProperty* edges_;
};

}  // namespace aabb_body_filter
