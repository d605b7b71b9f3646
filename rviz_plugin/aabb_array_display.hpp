// rviz display of aabb_body_filter/AABBArray: one transparent cuboid per link box, each at its
// link's pose in the message's frame, placed through rviz's frame manager.
#pragma once

#include <aabb_body_filter/AABBArray.h>

#include "rviz_plugin/boxes_view.hpp"

namespace aabb_body_filter
{
class AabbArrayDisplay : public BoxesDisplay<AABBArray>
{
public:
  AabbArrayDisplay() : BoxesDisplay<AABBArray>("AABBArray") {}

protected:
  Drawing draw(const AABBArray& msg) const override;
};

}  // namespace aabb_body_filter
