// aabb_publisher's messages serialized in C++ once per robot state: what stays the same from one
// state to the next (the shapes, the link boxes) is built into the message once, and each state
// only sets the header and the poses. rospy publishes the bytes as they are (ros_conversions.Serialized).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ros/serialization.h>

#include "aabb_body_filter/AABB.h"
#include "aabb_body_filter/AABBArray.h"
#include "aabb_body_filter/BodyShapes.h"

namespace py = pybind11;

namespace aabb_body_filter
{
namespace
{
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

void expectRows(const Array& a, std::size_t n, py::ssize_t columns, const char* what)
{
  if (a.ndim() != 2 || std::size_t(a.shape(0)) != n || a.shape(1) != columns)
    throw py::value_error(std::string(what) + " must have the shape (" + std::to_string(n) + ", " +
                          std::to_string(columns) + ")");
}

template <typename Message>
py::bytes serialized(const Message& msg)
{
  std::string bytes(ros::serialization::serializationLength(msg), '\0');
  ros::serialization::OStream stream(reinterpret_cast<uint8_t*>(&bytes[0]), uint32_t(bytes.size()));
  ros::serialization::serialize(stream, msg);
  return py::bytes(bytes);
}

void setHeader(std_msgs::Header& h, const std::string& frame_id, int64_t stamp_ns, uint32_t seq)
{
  h.frame_id = frame_id;
  h.stamp.fromNSec(uint64_t(stamp_ns));
  h.seq = seq;
}

void setPose(geometry_msgs::Pose& pose, const double* p, const double* q)
{
  pose.position.x = p[0], pose.position.y = p[1], pose.position.z = p[2];
  pose.orientation.x = q[0], pose.orientation.y = q[1], pose.orientation.z = q[2], pose.orientation.w = q[3];
}

py::bytes aabbBytes(const std::string& frame_id, int64_t stamp_ns, uint32_t seq, const Eigen::Vector3d& min,
                    const Eigen::Vector3d& size)
{
  AABB msg;
  setHeader(msg.header, frame_id, stamp_ns, seq);
  msg.aabb_min.x = min[0], msg.aabb_min.y = min[1], msg.aabb_min.z = min[2];
  msg.aabb_size.x = size[0], msg.aabb_size.y = size[1], msg.aabb_size.z = size[2];
  return serialized(msg);
}

// A message of per-item poses (AABBArray's boxes, BodyShapes' shapes) whose items are set once.
template <typename Message>
class PosedWriter
{
public:
  explicit PosedWriter(Message msg) : msg_(std::move(msg)) {}

  py::bytes serialize(const std::string& frame_id, int64_t stamp_ns, uint32_t seq, const Array& positions,
                      const Array& orientations)
  {
    auto& items = itemsOf(msg_);
    expectRows(positions, items.size(), 3, "positions");
    expectRows(orientations, items.size(), 4, "orientations");
    setHeader(msg_.header, frame_id, stamp_ns, seq);
    for (std::size_t i = 0; i < items.size(); ++i)
      setPose(items[i].pose, positions.data(i), orientations.data(i));
    return serialized(msg_);
  }

private:
  static auto& itemsOf(AABBArray& m) { return m.boxes; }
  static auto& itemsOf(BodyShapes& m) { return m.shapes; }
  Message msg_;
};

PosedWriter<AABBArray> linkBoxesWriter(const std::vector<std::string>& links, const Array& mins, const Array& sizes,
                                       const std::vector<double>& paddings)
{
  expectRows(mins, links.size(), 3, "mins");
  expectRows(sizes, links.size(), 3, "sizes");
  if (paddings.size() != links.size())
    throw py::value_error("one padding per link");
  AABBArray msg;
  for (std::size_t i = 0; i < links.size(); ++i)
  {
    LinkAABB b;
    b.link = links[i];
    b.aabb_min.x = mins.at(i, 0), b.aabb_min.y = mins.at(i, 1), b.aabb_min.z = mins.at(i, 2);
    b.aabb_size.x = sizes.at(i, 0), b.aabb_size.y = sizes.at(i, 1), b.aabb_size.z = sizes.at(i, 2);
    b.padding = paddings[i];
    msg.boxes.push_back(std::move(b));
  }
  return PosedWriter<AABBArray>(std::move(msg));
}

PosedWriter<BodyShapes> bodyShapesWriter(const std::vector<std::string>& links, const std::vector<uint8_t>& primitives,
                                         const std::vector<std::vector<double>>& dimensions,
                                         const std::vector<Array>& vertices,
                                         const std::vector<py::array_t<uint32_t, py::array::c_style | py::array::forcecast>>& triangles,
                                         const std::vector<double>& paddings)
{
  const std::size_t n = links.size();
  if (primitives.size() != n || dimensions.size() != n || vertices.size() != n || triangles.size() != n ||
      paddings.size() != n)
    throw py::value_error("one primitive, dimensions, vertices, triangles and padding per shape");
  BodyShapes msg;
  for (std::size_t i = 0; i < n; ++i)
  {
    BodyShape s;
    s.link = links[i];
    s.primitive.type = primitives[i];
    s.primitive.dimensions = dimensions[i];
    const Array& v = vertices[i];
    if (v.size() > 0)
    {
      expectRows(v, std::size_t(v.shape(0)), 3, "a hull's vertices");
      for (py::ssize_t k = 0; k < v.shape(0); ++k)
      {
        geometry_msgs::Point p;
        p.x = v.at(k, 0), p.y = v.at(k, 1), p.z = v.at(k, 2);
        s.hull.vertices.push_back(p);
      }
    }
    const auto& t = triangles[i];
    if (t.size() > 0)
    {
      if (t.ndim() != 2 || t.shape(1) != 3)
        throw py::value_error("a hull's triangles must have the shape (T, 3)");
      for (py::ssize_t k = 0; k < t.shape(0); ++k)
      {
        shape_msgs::MeshTriangle tri;
        tri.vertex_indices = {t.at(k, 0), t.at(k, 1), t.at(k, 2)};
        s.hull.triangles.push_back(tri);
      }
    }
    s.padding = paddings[i];
    s.pose.orientation.w = 1.0;
    msg.shapes.push_back(std::move(s));
  }
  return PosedWriter<BodyShapes>(std::move(msg));
}

template <typename Message>
void bindPosedWriter(py::module& m, const char* name, const char* doc)
{
  py::class_<PosedWriter<Message>>(m, name, doc)
      .def("serialize", &PosedWriter<Message>::serialize, py::arg("frame_id"), py::arg("stamp_ns"), py::arg("seq"),
           py::arg("positions"), py::arg("orientations"),
           "The message's bytes with this header and each item posed in frame_id (positions (N, 3),\n"
           "quaternions x y z w (N, 4)).");
}
}  // namespace

void bindMessageWriters(py::module& m)
{
  m.def("aabb_bytes", &aabbBytes, py::arg("frame_id"), py::arg("stamp_ns"), py::arg("seq"), py::arg("aabb_min"),
        py::arg("aabb_size"), "A serialized aabb_body_filter/AABB.");
  bindPosedWriter<AABBArray>(m, "LinkBoxesWriter", "Serialized AABBArrays of one set of link boxes.");
  bindPosedWriter<BodyShapes>(m, "BodyShapesWriter", "Serialized BodyShapes of one set of padded shapes.");
  m.def("link_boxes_writer", &linkBoxesWriter, py::arg("links"), py::arg("mins"), py::arg("sizes"), py::arg("paddings"),
        "A LinkBoxesWriter of these boxes: per link its name, corner and size in its own frame (L, 3) and padding.");
  m.def("body_shapes_writer", &bodyShapesWriter, py::arg("links"), py::arg("primitives"), py::arg("dimensions"),
        py::arg("vertices"), py::arg("triangles"), py::arg("paddings"),
        "A BodyShapesWriter of these shapes: per shape its link, SolidPrimitive type (0: a hull), dimensions,\n"
        "hull vertices (V, 3) and triangles (T, 3) (empty for a primitive) and padding.");
}

}  // namespace aabb_body_filter
