// The one place where ROS C++ messages meet the core's types (nodelet and rviz display).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <XmlRpcValue.h>
#include <ros/message_event.h>
#include <ros/time.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include "aabb_body_filter/AABB.h"
#include "aabb_body_filter/AABBArray.h"
#include "aabb_body_filter/BodyShapes.h"
#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/filter_session.hpp"
#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
// The layout of a sensor_msgs/PointCloud2 (or any type with its members): the one place a layout is
// read from a message.
template <typename Cloud>
CloudLayout layoutOf(const Cloud& cloud)
{
  CloudLayout layout{{}, cloud.width, cloud.height, cloud.point_step, cloud.row_step, bool(cloud.is_bigendian),
                     bool(cloud.is_dense)};
  for (const auto& f : cloud.fields)
    layout.fields.push_back(PointField{f.name, f.offset, f.datatype, f.count});
  return layout;
}

inline Eigen::Vector3d aabbMin(const AABB& msg) { return {msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z}; }
inline Eigen::Vector3d aabbSize(const AABB& msg) { return {msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z}; }

// Why the message cannot be used, or an empty string when it can.
inline std::string aabbProblem(const AABB& msg)
{
  return aabbProblem(msg.header.frame_id, aabbMin(msg), aabbSize(msg));
}

inline std::vector<LinkBox> linkBoxesOf(const AABBArray& msg)
{
  std::vector<LinkBox> links;
  links.reserve(msg.boxes.size());
  for (const LinkAABB& b : msg.boxes)
  {
    const auto& p = b.pose.position;
    const auto& q = b.pose.orientation;
    links.push_back(LinkBox{b.link, {b.aabb_min.x, b.aabb_min.y, b.aabb_min.z},
                            {b.aabb_size.x, b.aabb_size.y, b.aabb_size.z}, {p.x, p.y, p.z}, {q.x, q.y, q.z, q.w},
                            b.padding});
  }
  return links;
}

inline std::vector<PosedShape> bodyShapesOf(const BodyShapes& msg)
{
  std::vector<PosedShape> shapes;
  shapes.reserve(msg.shapes.size());
  for (const auto& s : msg.shapes)
  {
    PosedShape b;
    b.link = s.link;
    b.type = s.primitive.type;
    b.padding = s.padding;
    b.dimensions.assign(s.primitive.dimensions.begin(), s.primitive.dimensions.end());
    for (const auto& v : s.hull.vertices)
      b.vertices.emplace_back(v.x, v.y, v.z);
    for (const auto& t : s.hull.triangles)
      b.triangles.push_back({t.vertex_indices[0], t.vertex_indices[1], t.vertex_indices[2]});
    const auto& p = s.pose.position;
    const auto& q = s.pose.orientation;
    b.position = {p.x, p.y, p.z};
    b.orientation_xyzw = {q.x, q.y, q.z, q.w};
    shapes.push_back(std::move(b));
  }
  return shapes;
}

// Hands a box message (AABB, AABBArray, BodyShapes) to the session.
inline Outcome addBoxes(FilterSession& session, const AABB& msg, const Arrival& arrival)
{
  return session.addAabb(int64_t(msg.header.stamp.toNSec()), msg.header.frame_id, aabbMin(msg), aabbSize(msg), arrival);
}

inline Outcome addBoxes(FilterSession& session, const AABBArray& msg, const Arrival& arrival)
{
  return session.addLinkBoxes(int64_t(msg.header.stamp.toNSec()), msg.header.frame_id, linkBoxesOf(msg), arrival);
}

inline Outcome addBoxes(FilterSession& session, const BodyShapes& msg, const Arrival& arrival)
{
  return session.addBodyShapes(int64_t(msg.header.stamp.toNSec()), msg.header.frame_id, bodyShapesOf(msg), arrival);
}

inline ScanInfo scanInfoOf(const sensor_msgs::LaserScan& scan)
{
  return ScanInfo{int64_t(scan.header.stamp.toNSec()), scan.header.frame_id, scan.ranges.size(),
                  scan.intensities.size(), scan.angle_min, scan.angle_increment, scan.time_increment,
                  scan.range_min, scan.range_max};
}

// ROS time now and the publisher's caller id and header.seq, for the core's clock and loss checks.
template <typename Message>
Arrival arrivalOf(const ros::MessageEvent<const Message>& event)
{
  return Arrival{int64_t(ros::Time::now().toNSec()), event.getPublisherName(), event.getMessage()->header.seq};
}

inline FoundTransform foundOf(const geometry_msgs::TransformStamped& t)
{
  FoundTransform f;
  f.translation = Eigen::Vector3d(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
  f.rotation_xyzw = Eigen::Vector4d(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
                                    t.transform.rotation.w);
  return f;
}

// A parameter as the server holds it (XmlRpc's copy operators are not const, hence the copy).
inline ParamValue paramOf(XmlRpc::XmlRpcValue v)
{
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean: return ParamValue::of(bool(v));
    case XmlRpc::XmlRpcValue::TypeInt: return ParamValue::of(int64_t(int(v)));
    case XmlRpc::XmlRpcValue::TypeDouble: return ParamValue::of(double(v));
    case XmlRpc::XmlRpcValue::TypeString: return ParamValue::of(std::string(v));
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      std::vector<ParamValue> items;
      for (int i = 0; i < v.size(); ++i)
        items.push_back(paramOf(v[i]));
      return ParamValue::list(std::move(items));
    }
    case XmlRpc::XmlRpcValue::TypeStruct:
    {
      std::map<std::string, ParamValue> entries;
      for (auto& [key, value] : v)
        entries[key] = paramOf(value);
      return ParamValue::dict(std::move(entries));
    }
    default: return ParamValue{};
  }
}

// The private parameters of `names` that a node was given.
template <typename NodeHandle>
ParamMap givenParams(const NodeHandle& pnh, const std::vector<std::string>& names)
{
  ParamMap params;
  for (const std::string& name : names)
  {
    XmlRpc::XmlRpcValue value;
    if (pnh.getParam(name, value))
      params[name] = paramOf(value);
  }
  return params;
}

// The names of every private parameter a node has (the first name below its namespace).
template <typename NodeHandle>
std::vector<std::string> privateParamNames(const NodeHandle& pnh)
{
  std::vector<std::string> all, names;
  pnh.getParamNames(all);
  const std::string prefix = pnh.getNamespace() + "/";
  for (const std::string& key : all)
    if (key.compare(0, prefix.size(), prefix) == 0)
    {
      const std::string name = key.substr(prefix.size(), key.find('/', prefix.size()) - prefix.size());
      if (std::find(names.begin(), names.end(), name) == names.end())
        names.push_back(name);
    }
  return names;
}

}  // namespace aabb_body_filter
