// The Ogre objects of one body part under one scene node: a transparent box with its 12 edges, a
// cylinder, a sphere, a cone or a convex hull's triangles.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <OgreQuaternion.h>
#include <OgreVector3.h>

#include "aabb_body_filter/part_shape.hpp"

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
// A part in its own frame, and that frame in the message's frame.
struct PlacedShape
{
  Ogre::Vector3 position = Ogre::Vector3::ZERO;
  Ogre::Quaternion orientation = Ogre::Quaternion::IDENTITY;
  PartShape kind = PartShape::Box;
  Ogre::Vector3 min = Ogre::Vector3::ZERO;   // Box: its minimum corner
  Ogre::Vector3 size = Ogre::Vector3::ZERO;  // Box: its size
  float radius = 0, length = 0;              // Cylinder and Cone (about z), Sphere (radius)
  std::vector<Ogre::Vector3> vertices;       // Hull, with its outward triangles
  std::vector<uint32_t> triangles;           // Hull: three vertex indices each
};

class ShapeVisual
{
public:
  ShapeVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node);
  ~ShapeVisual();

  // The part in its own frame, and where its frame is in rviz's fixed frame.
  void setShape(const PlacedShape& shape, const Ogre::Vector3& frame_position, const Ogre::Quaternion& frame_orientation);
  void setColor(float r, float g, float b, float a);
  void setEdgesVisible(bool visible);  // a box's edges
  void setVisible(bool visible);

private:
  void rebuild(const PlacedShape& shape);
  void updateEdges();

  Ogre::SceneManager* scene_manager_;
  Ogre::SceneNode* frame_node_;
  std::unique_ptr<rviz::Shape> shape_;
  std::unique_ptr<rviz::BillboardLine> edges_;
  PartShape kind_ = PartShape::Box;
  std::vector<Ogre::Vector3> hull_;  // the hull shape_ holds
  Ogre::Vector3 min_ = Ogre::Vector3::ZERO;
  Ogre::Vector3 size_ = Ogre::Vector3::ZERO;
  float r_ = 1, g_ = 0.5, b_ = 0, a_ = 0.3;
  bool edges_visible_ = true;
};

}  // namespace aabb_body_filter
