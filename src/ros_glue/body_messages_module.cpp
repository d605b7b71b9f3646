// aabb_body_filter._body_messages: the body messages (AABB, AABBArray, BodyShapes) from their
// serialized bytes, as a rospy AnyMsg subscriber or a bag gives them, into a FilterSession through
// the conversions the nodelet and the rviz displays use: one conversion layer for every adapter; and
// aabb_publisher's own messages serialized (message_writers.cpp).
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ros/serialization.h>

#include "ros_glue/conversions.hpp"

namespace py = pybind11;

namespace aabb_body_filter
{
void bindMessageWriters(py::module& m);  // message_writers.cpp

namespace
{
template <typename Message>
Message deserialized(const std::string& bytes)
{
  Message msg;
  try
  {
    ros::serialization::IStream stream(reinterpret_cast<uint8_t*>(const_cast<char*>(bytes.data())),
                                       uint32_t(bytes.size()));
    ros::serialization::deserialize(stream, msg);
  }
  catch (const ros::Exception& e)
  {
    throw py::value_error(std::string("not a serialized ") + ros::message_traits::DataType<Message>::value() + ": " +
                          e.what());
  }
  return msg;
}

template <typename Message>
bool isA(const std::string& datatype)
{
  return datatype == ros::message_traits::DataType<Message>::value();
}

// Stores the message's boxes (FilterSession::addAabb, addLinkBoxes, addBodyShapes) as arrived at ROS
// time now_ns from `publisher`, with the message's own header.seq.
Outcome add(FilterSession& session, const std::string& datatype, const py::bytes& raw, int64_t now_ns,
            const std::string& publisher)
{
  const std::string bytes = raw;
  const auto addAs = [&](auto msg) {
    py::gil_scoped_release release;
    return addBoxes(session, msg, Arrival{now_ns, publisher, msg.header.seq});
  };
  if (isA<AABB>(datatype))
    return addAs(deserialized<AABB>(bytes));
  if (isA<AABBArray>(datatype))
    return addAs(deserialized<AABBArray>(bytes));
  if (isA<BodyShapes>(datatype))
    return addAs(deserialized<BodyShapes>(bytes));
  throw py::value_error("'" + datatype + "' is no body message (AABB, AABBArray, BodyShapes)");
}

template <typename Message>
std::pair<std::string, std::string> md5Of()
{
  return {ros::message_traits::DataType<Message>::value(), ros::message_traits::MD5Sum<Message>::value()};
}
}  // namespace
}  // namespace aabb_body_filter

PYBIND11_MODULE(_body_messages, m)
{
  using namespace aabb_body_filter;
  py::module::import("aabb_body_filter._core");  // FilterSession, Outcome
  m.doc() = "Body messages from their serialized bytes into a FilterSession, as the nodelet converts them, and\n"
            "aabb_publisher's serialized once per robot state.";
  m.def("add", &add, py::arg("session"), py::arg("datatype"), py::arg("raw"), py::arg("now_ns") = 0,
        py::arg("publisher") = "",
        "Hands a serialized body message of datatype ('aabb_body_filter/AABB', '.../AABBArray' or\n"
        "'.../BodyShapes', of this package's definitions) to the session, as arrived at ROS time now_ns (0: not\n"
        "known, not checked) from publisher (its caller id; '': no loss count). Returns its Outcome. ValueError\n"
        "for another datatype or bytes that are no such message.");
  bindMessageWriters(m);
  m.attr("MD5SUMS") = py::dict(py::cast(std::map<std::string, std::string>{md5Of<AABB>(), md5Of<AABBArray>(),
                                                                            md5Of<BodyShapes>()}));
}
