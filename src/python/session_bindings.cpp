// Bindings of the filter policy (FilterSession), its configuration and its messages' parts.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/filter_session.hpp"
#include "aabb_body_filter/time_jump.hpp"
#include "aabb_body_filter/rotation.hpp"
#include "python/buffers.hpp"
#include "python/param_bindings.hpp"

namespace aabb_body_filter
{
namespace python
{
namespace
{
// Each item: (tx, ty, tz, qx, qy, qz, qw) as tf2 found it, or a str saying why it was not found.
std::vector<FoundTransform> toFound(const py::sequence& found)
{
  std::vector<FoundTransform> out;
  for (const py::handle& item : found)
  {
    FoundTransform t;
    if (py::isinstance<py::str>(item))
      t.error = item.cast<std::string>();
    else
    {
      const auto v = item.cast<std::vector<double>>();
      if (v.size() != 7)
        throw py::value_error("a found transform is (tx, ty, tz, qx, qy, qz, qw) or an error string");
      t.translation = Eigen::Vector3d(v[0], v[1], v[2]);
      t.rotation_xyzw = Eigen::Vector4d(v[3], v[4], v[5], v[6]);
    }
    out.push_back(t);
  }
  return out;
}

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::VectorXd row(const Rows& a, py::ssize_t i, py::ssize_t columns)
{
  Eigen::VectorXd v(columns);
  for (py::ssize_t j = 0; j < columns; ++j)
    v[j] = a.at(i, j);
  return v;
}

// Raises ValueError unless each array has n rows of its number of columns.
void checkRows(std::initializer_list<std::tuple<const Rows*, py::ssize_t, const char*>> arrays, py::ssize_t n)
{
  for (const auto& [a, columns, name] : arrays)
    if (a->ndim() != 2 || a->shape(0) != n || a->shape(1) != columns)
      throw py::value_error(std::string(name) + " must have one row of " + std::to_string(columns) +
                            " numbers per link");
}

std::vector<LinkBox> toLinkBoxes(const std::vector<std::string>& links, const Rows& mins, const Rows& sizes,
                                 const Rows& positions, const Rows& orientations, const std::optional<Rows>& paddings)
{
  const auto n = py::ssize_t(links.size());
  checkRows({{&mins, 3, "mins"}, {&sizes, 3, "sizes"}, {&positions, 3, "positions"}, {&orientations, 4, "orientations"}},
            n);
  std::vector<LinkBox> boxes(links.size());
  for (py::ssize_t i = 0; i < n; ++i)
    boxes[i] = LinkBox{links[i], row(mins, i, 3), row(sizes, i, 3), row(positions, i, 3), row(orientations, i, 4)};
  if (paddings)
  {
    if (paddings->ndim() != 1 || paddings->shape(0) != n)
      throw py::value_error("paddings must have one number per link");
    for (py::ssize_t i = 0; i < n; ++i)
      boxes[i].padding = paddings->at(i);
  }
  return boxes;
}
using Triangles = py::array_t<uint32_t, py::array::c_style | py::array::forcecast>;

// The shapes of a BodyShapes message as ros_conversions.body_shape_arrays gives them.
std::vector<PosedShape> toBodyShapes(const std::vector<std::string>& links, const std::vector<uint8_t>& types,
                                    const std::vector<std::vector<double>>& dimensions, const Rows& positions,
                                    const Rows& orientations, const std::vector<Rows>& vertices,
                                    const std::vector<Triangles>& triangles, const std::vector<double>& paddings)
{
  const auto n = py::ssize_t(links.size());
  if (py::ssize_t(types.size()) != n || py::ssize_t(dimensions.size()) != n || py::ssize_t(vertices.size()) != n ||
      py::ssize_t(triangles.size()) != n || (!paddings.empty() && py::ssize_t(paddings.size()) != n))
    throw py::value_error("types, dimensions, vertices, triangles and paddings must have one item per link");
  checkRows({{&positions, 3, "positions"}, {&orientations, 4, "orientations"}}, n);
  std::vector<PosedShape> shapes(links.size());
  for (py::ssize_t i = 0; i < n; ++i)
  {
    PosedShape& b = shapes[i];
    b.link = links[i];
    b.type = types[i];
    b.padding = paddings.empty() ? 0.0 : paddings[i];
    b.dimensions = dimensions[i];
    b.position = row(positions, i, 3);
    b.orientation_xyzw = row(orientations, i, 4);
    const Rows& v = vertices[i];
    const Triangles& t = triangles[i];
    if ((v.size() && (v.ndim() != 2 || v.shape(1) != 3)) || (t.size() && (t.ndim() != 2 || t.shape(1) != 3)))
      throw py::value_error("a hull's vertices must have the shape (K, 3) and its triangles (T, 3)");
    for (py::ssize_t k = 0; v.size() && k < v.shape(0); ++k)
      b.vertices.emplace_back(v.at(k, 0), v.at(k, 1), v.at(k, 2));
    for (py::ssize_t k = 0; t.size() && k < t.shape(0); ++k)
      b.triangles.push_back({t.at(k, 0), t.at(k, 1), t.at(k, 2)});
  }
  return shapes;
}
}  // namespace

void bindSession(py::module& m)
{
  bindConfig<FilterConfig>(m, "FilterConfig", "body_filter's parameters, checked (include/aabb_body_filter/filter_config.hpp).")
      .def("startup_note", &FilterConfig::startupNote, "A line to log at start-up beside describe() ('' when none).");
  m.def(
      "look_up_in_order",
      [](const std::vector<TransformQuery>& queries, const py::function& look_up) {
        py::list found;
        lookUpInOrder(queries, [&](const TransformQuery& q) {
          const py::object item = look_up(q);
          found.append(item);
          FoundTransform t;
          if (py::isinstance<py::str>(item))
            t.error = item.cast<std::string>();
          return t;
        });
        return found;
      },
      py::arg("queries"), py::arg("look_up"),
      "[look_up(query) for query in queries] up to and with the first required one (query.wait) that is an\n"
      "error str (the rest would only be waited for in vain); look_up gives (tx, ty, tz, qx, qy, qz, qw) or\n"
      "why not (a str).");

  py::class_<CloudLayout>(m, "CloudLayout", "A PointCloud2's shape and fields, without its data.")
      .def(py::init(&makeLayout), py::arg("fields"), py::arg("width"), py::arg("height"), py::arg("point_step"),
           py::arg("row_step"), py::arg("is_bigendian") = false, py::arg("is_dense") = false)
      .def_property_readonly("fields",
                             [](const CloudLayout& l) {
                               std::vector<FieldTuple> fields;
                               for (const PointField& f : l.fields)
                                 fields.emplace_back(f.name, f.offset, f.datatype, f.count);
                               return fields;
                             })
      .def_readonly("width", &CloudLayout::width)
      .def_readonly("height", &CloudLayout::height)
      .def_readonly("point_step", &CloudLayout::point_step)
      .def_readonly("row_step", &CloudLayout::row_step)
      .def_readonly("is_bigendian", &CloudLayout::is_bigendian)
      .def_readonly("is_dense", &CloudLayout::is_dense);

  py::class_<ScanInfo>(m, "ScanInfo", "The parts of a LaserScan the policy reads (counts, not the ranges).")
      .def(py::init([](int64_t stamp_ns, std::string frame_id, std::size_t ranges, std::size_t intensities,
                       double angle_min, double angle_increment, double time_increment, double range_min,
                       double range_max) {
             return ScanInfo{stamp_ns,        std::move(frame_id), ranges,    intensities, angle_min,
                             angle_increment, time_increment,      range_min, range_max};
           }),
           py::arg("stamp_ns"), py::arg("frame_id"), py::arg("ranges"), py::arg("intensities"), py::arg("angle_min"),
           py::arg("angle_increment"), py::arg("time_increment"), py::arg("range_min"), py::arg("range_max"))
      .def_readonly("stamp_ns", &ScanInfo::stamp_ns)
      .def_readonly("frame_id", &ScanInfo::frame_id)
      .def_readonly("ranges", &ScanInfo::ranges)
      .def_readonly("intensities", &ScanInfo::intensities);

  py::class_<TransformQuery>(m, "TransformQuery", "A transform to look up: target <- source at stamp_ns.")
      .def_readonly("target_frame", &TransformQuery::target_frame)
      .def_readonly("source_frame", &TransformQuery::source_frame)
      .def_readonly("wait", &TransformQuery::wait, "False: optional, look it up without waiting")
      .def("timeout_ns", &TransformQuery::timeoutNs, py::arg("tf_timeout_ns"), "How long to wait for it (ns).")
      .def_readonly("stamp_ns", &TransformQuery::stamp_ns);

  py::class_<Outcome>(m, "Outcome", "What becomes of a message: its Verdict, its Reason, and a warning to log now\n"
                                    "('' when none or throttled).")
      .def_readonly("verdict", &Outcome::verdict)
      .def_readonly("reason", &Outcome::reason)
      .def_readonly("warning", &Outcome::warning)
      .def_readonly("note", &Outcome::note, "An expected event to log as INFO ('' when none).");

  py::class_<Plan>(m, "Plan", "The first phase: the outcome so far and, when 'ok', the transforms to look up.")
      .def_readonly("outcome", &Plan::outcome)
      .def_readonly("queries", &Plan::queries);

  py::class_<Arrival>(m, "Arrival", "When and from whom a message arrived: ROS time now (ns), caller id, header.seq.")
      .def(py::init([](int64_t now_ns, std::string publisher, uint32_t seq) {
             return Arrival{now_ns, std::move(publisher), seq};
           }),
           py::arg("now_ns"), py::arg("publisher") = "", py::arg("seq") = 0)
      .def_readonly("now_ns", &Arrival::now_ns)
      .def_readonly("publisher", &Arrival::publisher)
      .def_readonly("seq", &Arrival::seq);

  py::class_<FilterSession>(m, "FilterSession", "body_filter's policy for one node (see filter_session.hpp).")
      .def(py::init<const FilterConfig&>(), py::arg("config"))
      .def_property_readonly("config", &FilterSession::config)
      .def(
          "reconfigure",
          [](FilterSession& s, const py::dict& requested) { return answerTuple(s.reconfigure(toParams(requested))); },
          py::arg("requested"),
          "One dynamic_reconfigure call ({name: value} as the .cfg names them): the first only reads. Returns\n"
          "(the values in force, a line to log or '', whether the request was refused).")
      .def(
          "retune", [](FilterSession& s, const py::dict& changes) { return s.retune(toParams(changes)); },
          py::arg("changes"),
          "Sets the tunable parameters in changes ({name: value}) from the next message on; returns the\n"
          "configuration in force. Raises ValueError (and changes nothing) for a value start-up would reject.")
      .def("add_aabb", &FilterSession::addAabb, py::arg("stamp_ns"), py::arg("frame_id"), py::arg("min"),
           py::arg("size"), py::arg("arrival") = py::none(),
           "Stores a box (min corner and size, metres); returns its Outcome. Without an Arrival the clock\n"
           "checks (future_aabb, jumps back of ROS time) are skipped.")
      .def(
          "add_link_boxes",
          [](FilterSession& s, int64_t stamp_ns, const std::string& frame_id, const std::vector<std::string>& links,
             const Rows& mins, const Rows& sizes, const Rows& positions, const Rows& orientations,
             const std::optional<Rows>& paddings, const std::optional<Arrival>& arrival) {
            return s.addLinkBoxes(stamp_ns, frame_id, toLinkBoxes(links, mins, sizes, positions, orientations, paddings),
                                  arrival);
          },
          py::arg("stamp_ns"), py::arg("frame_id"), py::arg("links"), py::arg("mins"), py::arg("sizes"),
          py::arg("positions"), py::arg("orientations"), py::arg("paddings") = py::none(),
          py::arg("arrival") = py::none(),
          "Stores one box per link (an AABBArray): mins, sizes (N, 3) in each link's frame, the links' poses\n"
          "in frame_id as positions (N, 3) and quaternions (N, 4, x y z w), and paddings (N, m: the margin\n"
          "beyond each link's shapes that the ray test takes off; default 0). Returns its Outcome; from the\n"
          "first one on, add_aabb's boxes are ignored.")
      .def(
          "add_body_shapes",
          [](FilterSession& s, int64_t stamp_ns, const std::string& frame_id, const std::vector<std::string>& links,
             const std::vector<uint8_t>& types, const std::vector<std::vector<double>>& dimensions,
             const Rows& positions, const Rows& orientations, const std::vector<Rows>& vertices,
             const std::vector<Triangles>& triangles, const std::vector<double>& paddings,
             const std::optional<Arrival>& arrival) {
            return s.addBodyShapes(
                stamp_ns, frame_id,
                toBodyShapes(links, types, dimensions, positions, orientations, vertices, triangles, paddings), arrival);
          },
          py::arg("stamp_ns"), py::arg("frame_id"), py::arg("links"), py::arg("types"), py::arg("dimensions"),
          py::arg("positions"), py::arg("orientations"), py::arg("vertices"), py::arg("triangles"),
          py::arg("paddings") = std::vector<double>{}, py::arg("arrival") = py::none(),
          "Stores the exact body (a BodyShapes): per shape its link, its type as shape_msgs/SolidPrimitive\n"
          "numbers it (0: a hull) and dimensions as SolidPrimitive's (box x y z, cylinder height radius,\n"
          "sphere radius), its pose in frame_id\n"
          "(positions (N, 3), quaternions (N, 4) x y z w) and for a hull its vertices (K, 3) and outward\n"
          "triangles (T, 3) (empty arrays for primitives), and what each was padded by (m; default none).\n"
          "Returns its Outcome; from the first one on, link\n"
          "boxes and AABBs are ignored.")
      .def(
          "plan_cloud",
          [](FilterSession& s, int64_t stamp_ns, const std::string& frame_id, const CloudLayout& layout,
             const py::object& data, const std::optional<Arrival>& arrival) {
            const ByteView in(data);
            py::gil_scoped_release release;
            return s.planCloud(stamp_ns, frame_id, layout, in.data(), in.size(), arrival);
          },
          py::arg("stamp_ns"), py::arg("frame_id"), py::arg("layout"), py::arg("data"), py::arg("arrival") = py::none())
      .def(
          "filter_cloud",
          [](FilterSession& s, const Plan& plan, const py::sequence& found, const CloudLayout& layout,
             const py::object& data, bool return_removed) {
            const std::vector<FoundTransform> transforms = toFound(found);
            const ByteView in(data);
            CropBuffers buffers(in.size(), return_removed);
            CloudResult r;
            {
              py::gil_scoped_release release;
              r = s.filterCloud(plan, transforms, layout, in.data(), in.size(), buffers.out(), buffers.removed());
            }
            return py::make_tuple(r.outcome, r.outcome.verdict == Verdict::Ok ? py::object(buffers.result(r.crop))
                                                                                : py::none());
          },
          py::arg("plan"), py::arg("found"), py::arg("layout"), py::arg("data"), py::arg("return_removed") = false,
          "found: one item per plan.queries, in order: (tx, ty, tz, qx, qy, qz, qw) or an error str (the\n"
          "list may end at the first error). Returns (Outcome, crop result dict as crop() or None).")
      .def(
          "filter_serialized_cloud",
          [](FilterSession& s, const Plan& plan, const py::sequence& found, const CloudLayout& layout,
             const py::object& raw, std::size_t shape_at, std::size_t steps_at) {
            const std::vector<FoundTransform> transforms = toFound(found);
            const ByteView in(raw);
            SerializedCloud cloud(in, shape_at, steps_at);
            CloudResult r;
            {
              py::gil_scoped_release release;
              r = s.filterCloud(plan, transforms, layout, cloud.inData(), cloud.dataSize(), cloud.outData(), nullptr);
            }
            return py::make_tuple(r.outcome, r.outcome.verdict == Verdict::Ok ? py::object(cloud.finish(r.crop))
                                                                                : py::none());
          },
          py::arg("plan"), py::arg("found"), py::arg("layout"), py::arg("raw"), py::arg("shape_at"),
          py::arg("steps_at"),
          "As filter_cloud, of a whole serialized sensor_msgs/PointCloud2 (raw: its bytes; shape_at: where\n"
          "height, width start; steps_at: where is_bigendian, point_step, row_step start). Returns\n"
          "(Outcome, the filtered cloud serialized the same way, every other byte as it was, or None).")
      .def("plan_scan", &FilterSession::planScan, py::arg("scan"), py::arg("arrival") = py::none())
      .def(
          "filter_scan",
          [](FilterSession& s, const Plan& plan, const py::sequence& found, const ScanInfo& scan,
             const py::array_t<float, py::array::c_style | py::array::forcecast>& ranges, bool return_removed) {
            const std::vector<FoundTransform> transforms = toFound(found);
            if (std::size_t(ranges.size()) != scan.ranges)
              throw py::value_error("ranges has " + std::to_string(ranges.size()) + " values, scan.ranges says " +
                                    std::to_string(scan.ranges));
            py::array_t<float> out{py::ssize_t(scan.ranges)};
            py::array_t<float> removed{py::ssize_t(return_removed ? scan.ranges : 0)};
            const float* in = ranges.data();
            float* out_ptr = out.mutable_data();
            float* removed_ptr = return_removed ? removed.mutable_data() : nullptr;
            ScanResult r;
            {
              py::gil_scoped_release release;
              r = s.filterScan(plan, transforms, scan, in, out_ptr, removed_ptr);
            }
            const bool ok = r.outcome.verdict == Verdict::Ok;
            return py::make_tuple(r.outcome, ok ? py::object(out) : py::none(),
                                  ok && return_removed ? py::object(removed) : py::none());
          },
          py::arg("plan"), py::arg("found"), py::arg("scan"), py::arg("ranges"), py::arg("return_removed") = false,
          "Returns (Outcome, ranges, removed ranges (NaN for kept beams)) as float32 arrays, None unless\n"
          "'ok' (removed also None without return_removed).")
      .def(
          "transforms_ahead", &FilterSession::transformsAhead, py::arg("count"),
          "The adapter's tf left out count transforms stamped beyond ~max_clock_skew: counted; returns the\n"
          "line to log ('' when throttled).")
      .def(
          "report", [](FilterSession& s) { return reportTuple(s.report()); },
          "(level 0/1/2, summary, [(key, value)]) as diagnostic_msgs/DiagnosticStatus.");
}

}  // namespace python
}  // namespace aabb_body_filter
