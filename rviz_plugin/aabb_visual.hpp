// The Ogre objects of one AABB: a transparent cube and its 12 edges, under one scene node.
#pragma once

#include <memory>

#include <OgreQuaternion.h>
#include <OgreVector3.h>

namespace Ogre
{
class SceneManager;
class SceneNode;
}  // namespace Ogre

namespace rviz
{
class BillboardLine;
class Shape;
}  // namespace rviz

namespace aabb_body_filter
{
class AabbVisual
{
public:
  AabbVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node);
  ~AabbVisual();

  // The box in its own frame: minimum corner and size, metres.
  void setBox(const Ogre::Vector3& min, const Ogre::Vector3& size);
  // Where the box's frame is in rviz's fixed frame.
  void setFramePose(const Ogre::Vector3& position, const Ogre::Quaternion& orientation);
  void setColor(float r, float g, float b, float a);
  void setEdgesVisible(bool visible);
  void setVisible(bool visible);

private:
  void updateEdges();

  Ogre::SceneManager* scene_manager_;
  Ogre::SceneNode* frame_node_;
  std::unique_ptr<rviz::Shape> cube_;
  std::unique_ptr<rviz::BillboardLine> edges_;
  Ogre::Vector3 min_ = Ogre::Vector3::ZERO;
  Ogre::Vector3 size_ = Ogre::Vector3::ZERO;
  float r_ = 1, g_ = 0.5, b_ = 0, a_ = 0.3;
  bool edges_visible_ = true;
};

}  // namespace aabb_body_filter
