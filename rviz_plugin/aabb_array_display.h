// rviz display of aabb_body_filter/AABBArray: one transparent cuboid per link box, each at its
// link's pose in the message's frame, placed through rviz's frame manager.
#pragma once

#ifndef Q_MOC_RUN
#include <memory>

#include <aabb_body_filter/AABBArray.h>
#include <rviz/message_filter_display.h>
#endif

namespace aabb_body_filter
{
class BoxesView;

class AabbArrayDisplay : public rviz::MessageFilterDisplay<aabb_body_filter::AABBArray>
{
  Q_OBJECT
public:
  AabbArrayDisplay();
  ~AabbArrayDisplay() override;

protected:
  void onInitialize() override;
  void reset() override;

private Q_SLOTS:
  void updateAppearance();
  void hideBoxes();

private:
  void processMessage(const aabb_body_filter::AABBArray::ConstPtr& msg) override;

  std::unique_ptr<BoxesView> view_;
};

}  // namespace aabb_body_filter
