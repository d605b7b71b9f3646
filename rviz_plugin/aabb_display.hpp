// rviz display of aabb_body_filter/AABB: a transparent cuboid placed through rviz's frame manager.
#pragma once

#include <aabb_body_filter/AABB.h>

#include "rviz_plugin/boxes_view.hpp"

namespace aabb_body_filter
{
class AabbDisplay : public BoxesDisplay<AABB>
{
public:
  AabbDisplay() : BoxesDisplay<AABB>("AABB") {}

protected:
  Drawing draw(const AABB& msg) const override;
};

}  // namespace aabb_body_filter
