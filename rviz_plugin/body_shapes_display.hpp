// rviz display of aabb_body_filter/BodyShapes: every collision shape as itself (boxes, cylinders,
// spheres, convex hulls), transparent, at its pose in the message's frame placed through rviz's
// frame manager.
#pragma once

#include <aabb_body_filter/BodyShapes.h>

#include "rviz_plugin/boxes_view.hpp"

namespace aabb_body_filter
{
class BodyShapesDisplay : public BoxesDisplay<BodyShapes>
{
public:
  BodyShapesDisplay() : BoxesDisplay<BodyShapes>("BodyShapes") {}

protected:
  Drawing draw(const BodyShapes& msg) const override;
};

}  // namespace aabb_body_filter
