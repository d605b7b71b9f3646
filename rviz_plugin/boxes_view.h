// What the box displays share: the Color / Alpha / Show Edges properties and the cuboids of one
// message, placed where tf puts the message's frame, with the display's status saying why not.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <OgreQuaternion.h>
#include <OgreVector3.h>
#include <QString>
#include <std_msgs/Header.h>

namespace Ogre
{
class SceneManager;
class SceneNode;
}  // namespace Ogre

namespace rviz
{
class BoolProperty;
class ColorProperty;
class Display;
class DisplayContext;
class FloatProperty;
}  // namespace rviz

namespace aabb_body_filter
{
class AabbVisual;

// A box, axis-aligned in its own frame (min corner, size), and that frame in the message's frame.
struct PlacedBox
{
  Ogre::Vector3 position = Ogre::Vector3::ZERO;
  Ogre::Quaternion orientation = Ogre::Quaternion::IDENTITY;
  Ogre::Vector3 min = Ogre::Vector3::ZERO;
  Ogre::Vector3 size = Ogre::Vector3::ZERO;
};

class BoxesView
{
public:
  // Adds the properties to `display`; a change calls its `slot` (which calls updateAppearance).
  BoxesView(rviz::Display* display, const char* slot);
  ~BoxesView();

  void attach(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent);
  // Draws `boxes` in header's frame, or hides them and sets the status `what` to the error:
  // `problem` (why the message is invalid) or a missing transform; else to `ok_text`.
  void show(rviz::DisplayContext* context, const std_msgs::Header& header, const std::string& problem,
            const std::vector<PlacedBox>& boxes, const QString& what, const QString& ok_text);
  void hide();
  void clear();
  void updateAppearance();

private:
  void applyAppearance(AabbVisual& visual) const;

  rviz::Display* display_;
  rviz::ColorProperty* color_;
  rviz::FloatProperty* alpha_;
  rviz::BoolProperty* edges_;
  Ogre::SceneManager* scene_manager_ = nullptr;
  Ogre::SceneNode* parent_ = nullptr;
  std::vector<std::unique_ptr<AabbVisual>> visuals_;
};

}  // namespace aabb_body_filter
