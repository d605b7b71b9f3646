// aabb_body_filter._tf: a tf2::BufferCore fed with serialized tf2_msgs/TFMessage bytes (as a rospy
// AnyMsg subscriber or a bag gives them) and asked for many frames' poses at once. tf2_ros's Python
// listener and lookups cost tens of microseconds per transform in Python objects; a robot of
// hundreds of links needs its poses in one call.
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ros/serialization.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "aabb_body_filter/rotation.hpp"
#include "aabb_body_filter/shape_poser.hpp"
#include "ros_glue/tf_intake.hpp"

namespace py = pybind11;

namespace aabb_body_filter
{
namespace
{
ros::Time rosTime(int64_t ns)
{
  ros::Time t;
  t.fromNSec(uint64_t(ns));
  return t;
}

Eigen::Isometry3d poseOfTransform(const geometry_msgs::Transform& t)
{
  return poseOf({t.translation.x, t.translation.y, t.translation.z},
                {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w});
}

class TransformBuffer
{
public:
  TransformBuffer(double cache_seconds, int64_t max_clock_skew_ns)
    : core_(ros::Duration(cache_seconds)), intake_(core_, max_clock_skew_ns)
  {
  }

  // Adds one serialized TFMessage as TfIntake::add; returns (jumped back ns, refused, ahead).
  py::tuple addMessage(const py::bytes& raw, const std::string& authority, bool is_static, int64_t now_ns)
  {
    const std::string bytes = raw;
    tf2_msgs::TFMessage msg;
    try
    {
      ros::serialization::IStream stream(reinterpret_cast<uint8_t*>(const_cast<char*>(bytes.data())),
                                         uint32_t(bytes.size()));
      ros::serialization::deserialize(stream, msg);
    }
    catch (const ros::Exception& e)
    {
      throw py::value_error(std::string("not a serialized tf2_msgs/TFMessage: ") + e.what());
    }
    const TfIntake::Added added = intake_.add(msg, authority, is_static, now_ns);
    return py::make_tuple(added.jumped_back_ns, added.refused, added.ahead);
  }

  int64_t checkClock(int64_t now_ns) { return intake_.checkClock(now_ns); }

  void clear() { core_.clear(); }

  // The poser's shapes on the sources (its links, in its order) at one common time: (PosedBody or
  // None when a frame is missing, stamp ns (0: all static), {frame: why missing}). One call per box.
  py::tuple posedBody(const std::string& target, const std::vector<std::string>& sources, const ShapePoser& poser,
                      double padding_scale, const Eigen::Vector3d& tolerance) const
  {
    std::vector<Eigen::Isometry3d> poses;
    Failed failed;
    int64_t common;
    PosedBody body;
    {
      py::gil_scoped_release release;
      common = lookupCommon(target, sources, poses, failed);
      if (failed.empty())
        poser.poseBody(std::move(poses), padding_scale, tolerance, body);
    }
    return py::make_tuple(failed.empty() ? py::cast(std::move(body)) : py::none(), common, missingOf(failed));
  }

  // target <- source at a time as body_filter takes it: (tx, ty, tz, qx, qy, qz, qw), or tf2's
  // reason why not (a str).
  py::object lookup(const std::string& target, const std::string& source, int64_t stamp_ns) const
  {
    geometry_msgs::TransformStamped t;
    try
    {
      py::gil_scoped_release release;
      t = core_.lookupTransform(target, source, rosTime(stamp_ns));
    }
    catch (const tf2::TransformException& e)
    {
      return py::str(e.what());
    }
    const auto& p = t.transform.translation;
    const auto& q = t.transform.rotation;
    return py::make_tuple(p.x, p.y, p.z, q.x, q.y, q.z, q.w);
  }

private:
  using Failed = std::vector<std::pair<std::string, std::string>>;  // (frame, why it is missing)

  // target <- each source at one time common to all: every frame's newest transform, then the
  // frames updated later than the oldest moving one looked up again at its time. Returns that time
  // (0: all static); `poses` are only valid when nothing failed.
  int64_t lookupCommon(const std::string& target, const std::vector<std::string>& sources,
                       std::vector<Eigen::Isometry3d>& poses, Failed& failed) const
  {
    std::vector<geometry_msgs::TransformStamped> found(sources.size());
    int64_t common = 0;
    for (std::size_t i = 0; i < sources.size(); ++i)
    {
      try
      {
        found[i] = core_.lookupTransform(target, sources[i], ros::Time(0));
        const int64_t stamp = int64_t(found[i].header.stamp.toNSec());
        if (stamp != 0 && (common == 0 || stamp < common))
          common = stamp;
      }
      catch (const tf2::TransformException& e)
      {
        failed.emplace_back(sources[i], e.what());
      }
    }
    for (std::size_t i = 0; failed.empty() && i < sources.size(); ++i)
    {
      const int64_t stamp = int64_t(found[i].header.stamp.toNSec());
      if (stamp != 0 && stamp != common)
      {
        try
        {
          found[i] = core_.lookupTransform(target, sources[i], rosTime(common));
        }
        catch (const tf2::TransformException& e)
        {
          failed.emplace_back(sources[i], e.what());
        }
      }
    }
    poses.resize(sources.size());
    for (std::size_t i = 0; failed.empty() && i < sources.size(); ++i)
      poses[i] = poseOfTransform(found[i].transform);
    return common;
  }

  static py::dict missingOf(const Failed& failed)
  {
    py::dict missing;
    for (const auto& f : failed)
      missing[py::str(f.first)] = f.second;
    return missing;
  }

  tf2::BufferCore core_;
  TfIntake intake_;
};

}  // namespace
}  // namespace aabb_body_filter

PYBIND11_MODULE(_tf, m)
{
  using aabb_body_filter::TransformBuffer;
  m.doc() = "A tf2::BufferCore fed with serialized TFMessages, asked for many poses at once.";
  py::class_<TransformBuffer>(m, "TransformBuffer")
      .def(py::init<double, int64_t>(), py::arg("cache_seconds"), py::arg("max_clock_skew_ns"))
      .def("add_message", &TransformBuffer::addMessage, py::arg("raw"), py::arg("authority"), py::arg("is_static"),
           py::arg("now_ns") = 0,
           "Adds a serialized tf2_msgs/TFMessage received at ROS time now_ns: cleared first when ROS time\n"
           "jumped back since the last message or check, and its moving transforms stamped more than\n"
           "max_clock_skew_ns after now_ns left out (now_ns 0: no checks). Returns (ns jumped back or 0, how\n"
           "many tf2 refused, how many were left out). ValueError if the bytes are no TFMessage.")
      .def("check_clock", &TransformBuffer::checkClock, py::arg("now_ns"),
           "Clears the buffer when ROS time jumped back since the last message or check; returns how far (ns) or 0.")
      .def("clear", &TransformBuffer::clear, "Forgets every transform but the static ones (as tf2 does).")
      .def("posed_body", &TransformBuffer::posedBody, py::arg("target"), py::arg("sources"), py::arg("poser"),
           py::arg("padding_scale"), py::arg("tolerance"),
           "target <- each source at one common time (every frame's newest transform, those newer than the\n"
           "oldest moving one looked up again at its time), posed by _core.ShapePoser.pose_body, the poser's\n"
           "links being the sources: (_core.PosedBody or None when a frame is missing, stamp ns, 0 when every\n"
           "one is static, {frame: why it is missing}).")
      .def("lookup", &TransformBuffer::lookup, py::arg("target"), py::arg("source"), py::arg("stamp_ns"),
           "target <- source at stamp_ns (0: the newest) as FilterSession takes it, (tx, ty, tz, qx, qy, qz, qw),\n"
           "or tf2's reason why there is none (a str).");
}
