#include "rviz_plugin/shape_visual.hpp"

#include <OgreSceneManager.h>
#include <OgreSceneNode.h>
#include <rviz/ogre_helpers/billboard_line.h>
#include <rviz/ogre_helpers/mesh_shape.h>
#include <rviz/ogre_helpers/shape.h>

namespace aabb_body_filter
{
namespace
{
constexpr float kEdgeWidth = 0.01f;  // metres
}

ShapeVisual::ShapeVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node)
  : scene_manager_(scene_manager), frame_node_(parent_node->createChildSceneNode())
{
  shape_.reset(new rviz::Shape(rviz::Shape::Cube, scene_manager_, frame_node_));
  edges_.reset(new rviz::BillboardLine(scene_manager_, frame_node_));
  edges_->setLineWidth(kEdgeWidth);
  setColor(r_, g_, b_, a_);
}

ShapeVisual::~ShapeVisual()
{
  edges_.reset();
  shape_.reset();
  scene_manager_->destroySceneNode(frame_node_);
}

void ShapeVisual::setShape(const PlacedShape& s, const Ogre::Vector3& frame_position,
                           const Ogre::Quaternion& frame_orientation)
{
  frame_node_->setPosition(frame_position + frame_orientation * s.position);
  frame_node_->setOrientation(frame_orientation * s.orientation);
  if (s.kind != kind_ || (s.kind == PartShape::Hull && s.vertices != hull_))
    rebuild(s);
  switch (s.kind)
  {
    case PartShape::Box:
      min_ = s.min;
      size_ = s.size;
      shape_->setPosition(s.min + s.size / 2);
      shape_->setScale(s.size);
      break;
    case PartShape::Cylinder:
      // rviz's cylinder runs along its y axis (as rviz's own robot model turns it): onto z
      shape_->setOrientation(Ogre::Quaternion(Ogre::Degree(90), Ogre::Vector3::UNIT_X));
      shape_->setScale(Ogre::Vector3(2 * s.radius, s.length, 2 * s.radius));
      break;
    case PartShape::Sphere: shape_->setScale(Ogre::Vector3(2 * s.radius)); break;
    case PartShape::Cone:
      // rviz's cone stands on its y axis, its tip at +y (as rviz's arrows use it): onto z, centred in
      // its bounds (base at min.z, tip at max.z)
      shape_->setOrientation(Ogre::Quaternion(Ogre::Degree(90), Ogre::Vector3::UNIT_X));
      shape_->setPosition(s.min + s.size / 2);
      shape_->setScale(Ogre::Vector3(2 * s.radius, s.length, 2 * s.radius));
      break;
    case PartShape::Hull: break;
  }
  updateEdges();
}

// A new Ogre object when the kind changes (or a hull's vertices do), in the colour in force.
void ShapeVisual::rebuild(const PlacedShape& s)
{
  kind_ = s.kind;
  shape_.reset();
  switch (s.kind)
  {
    case PartShape::Box: shape_.reset(new rviz::Shape(rviz::Shape::Cube, scene_manager_, frame_node_)); break;
    case PartShape::Cylinder: shape_.reset(new rviz::Shape(rviz::Shape::Cylinder, scene_manager_, frame_node_)); break;
    case PartShape::Sphere: shape_.reset(new rviz::Shape(rviz::Shape::Sphere, scene_manager_, frame_node_)); break;
    case PartShape::Cone: shape_.reset(new rviz::Shape(rviz::Shape::Cone, scene_manager_, frame_node_)); break;
    case PartShape::Hull:
    {
      auto* mesh = new rviz::MeshShape(scene_manager_, frame_node_);
      shape_.reset(mesh);
      hull_ = s.vertices;
      mesh->estimateVertexCount(s.triangles.size());
      mesh->beginTriangles();
      // each triangle its own vertices, with its face's normal: flat-shaded faces
      for (std::size_t t = 0; t + 2 < s.triangles.size(); t += 3)
      {
        const Ogre::Vector3 &a = s.vertices[s.triangles[t]], &b = s.vertices[s.triangles[t + 1]],
                            &c = s.vertices[s.triangles[t + 2]];
        const Ogre::Vector3 normal = (b - a).crossProduct(c - a).normalisedCopy();
        for (const Ogre::Vector3* v : {&a, &b, &c})
          mesh->addVertex(*v, normal);
        mesh->addTriangle(unsigned(t), unsigned(t + 1), unsigned(t + 2));
      }
      mesh->endTriangles();
      break;
    }
  }
  shape_->setColor(r_, g_, b_, a_);
}

void ShapeVisual::setColor(float r, float g, float b, float a)
{
  r_ = r, g_ = g, b_ = b, a_ = a;
  shape_->setColor(r, g, b, a);
  updateEdges();
}

void ShapeVisual::setEdgesVisible(bool visible)
{
  edges_visible_ = visible;
  updateEdges();
}

void ShapeVisual::setVisible(bool visible) { frame_node_->setVisible(visible); }

void ShapeVisual::updateEdges()
{
  edges_->clear();
  if (!edges_visible_ || kind_ != PartShape::Box)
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
