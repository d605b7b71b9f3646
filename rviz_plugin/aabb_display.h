// rviz display of aabb_body_filter/AABB: a transparent cuboid placed through rviz's frame manager.
#pragma once

#ifndef Q_MOC_RUN
#include <memory>

#include <aabb_body_filter/AABB.h>
#include <rviz/message_filter_display.h>
#endif

namespace aabb_body_filter
{
class BoxesView;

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
  void hideBoxes();

private:
  void processMessage(const aabb_body_filter::AABB::ConstPtr& msg) override;

  std::unique_ptr<BoxesView> view_;
};

}  // namespace aabb_body_filter
