// rviz display of aabb_body_filter/AABB: a transparent cuboid placed through rviz's frame manager.
#pragma once

#ifndef Q_MOC_RUN
#include <memory>

#include <aabb_body_filter/AABB.h>
#include <rviz/message_filter_display.h>
#endif

namespace rviz
{
class BoolProperty;
class ColorProperty;
class FloatProperty;
}  // namespace rviz

namespace aabb_body_filter
{
class AabbVisual;

class AabbDisplay : public rviz::MessageFilterDisplay<aabb_body_filter::AABB>
{
  Q_OBJECT
public:
  AabbDisplay();
  ~AabbDisplay() override;

protected:
  void onInitialize() override;
  void reset() override;

private Q_SLOTS:
  void updateAppearance();
  void hideBox();

private:
  void processMessage(const aabb_body_filter::AABB::ConstPtr& msg) override;

  std::unique_ptr<AabbVisual> visual_;
  rviz::ColorProperty* color_property_;
  rviz::FloatProperty* alpha_property_;
  rviz::BoolProperty* edges_property_;
};

}  // namespace aabb_body_filter
