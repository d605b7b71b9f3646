#include "rviz_plugin/aabb_visual.hpp"

#include <OgreSceneManager.h>
#include <OgreSceneNode.h>
#include <rviz/ogre_helpers/billboard_line.h>
#include <rviz/ogre_helpers/shape.h>

namespace aabb_body_filter
{
namespace
{
constexpr float kEdgeWidth = 0.01f;  // metres
}

AabbVisual::AabbVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node)
  : scene_manager_(scene_manager), frame_node_(parent_node->createChildSceneNode())
{
  cube_.reset(new rviz::Shape(rviz::Shape::Cube, scene_manager_, frame_node_));
  edges_.reset(new rviz::BillboardLine(scene_manager_, frame_node_));
  edges_->setLineWidth(kEdgeWidth);
  setColor(r_, g_, b_, a_);
}

AabbVisual::~AabbVisual()
{
  edges_.reset();
  cube_.reset();
  scene_manager_->destroySceneNode(frame_node_);
}

void AabbVisual::setBox(const Ogre::Vector3& min, const Ogre::Vector3& size)
{
  min_ = min;
  size_ = size;
  cube_->setPosition(min + size / 2);
  cube_->setScale(size);
  updateEdges();
}

void AabbVisual::setFramePose(const Ogre::Vector3& position, const Ogre::Quaternion& orientation)
{
  frame_node_->setPosition(position);
  frame_node_->setOrientation(orientation);
}

void AabbVisual::setColor(float r, float g, float b, float a)
{
  r_ = r, g_ = g, b_ = b, a_ = a;
  cube_->setColor(r, g, b, a);
  updateEdges();
}

void AabbVisual::setEdgesVisible(bool visible)
{
  edges_visible_ = visible;
  updateEdges();
}

void AabbVisual::setVisible(bool visible) { frame_node_->setVisible(visible); }

void AabbVisual::updateEdges()
{
  edges_->clear();
  if (!edges_visible_)
    return;
  const Ogre::Vector3 max = min_ + size_;
  auto corner = [&](int i) {
    return Ogre::Vector3(i & 1 ? max.x : min_.x, i & 2 ? max.y : min_.y, i & 4 ? max.z : min_.z);
  };
  // Corners differing in exactly one bit share an edge.
  const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                            {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  edges_->setMaxPointsPerLine(2);
  edges_->setNumLines(12);
  const Ogre::ColourValue colour(r_, g_, b_, 1.0f);  // opaque edges outline the transparent box
  for (int k = 0; k < 12; ++k)
  {
    if (k > 0)
      edges_->newLine();
    edges_->addPoint(corner(edges[k][0]), colour);
    edges_->addPoint(corner(edges[k][1]), colour);
  }
}

}  // namespace aabb_body_filter
