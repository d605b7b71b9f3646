// Buffers between Python and the core: read in place, written straight into bytes objects.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/crop.hpp"

namespace aabb_body_filter
{
namespace python
{
namespace py = pybind11;
using FieldTuple = std::tuple<std::string, uint32_t, uint8_t, uint32_t>;

// A read-only, contiguous view of any buffer (bytes, bytearray, memoryview, numpy), no copy.
class ByteView
{
public:
  explicit ByteView(const py::object& obj)
  {
    if (PyObject_GetBuffer(obj.ptr(), &view_, PyBUF_SIMPLE) != 0)
    {
      PyErr_Clear();
      throw py::value_error("data must be a contiguous bytes-like object (bytes, bytearray, memoryview, numpy)");
    }
  }
  ~ByteView() { PyBuffer_Release(&view_); }
  ByteView(const ByteView&) = delete;
  ByteView& operator=(const ByteView&) = delete;
  const uint8_t* data() const { return static_cast<const uint8_t*>(view_.buf); }
  std::size_t size() const { return std::size_t(view_.len); }

private:
  Py_buffer view_{};
};

inline CloudLayout makeLayout(const std::vector<FieldTuple>& fields, uint32_t width, uint32_t height, uint32_t point_step,
                              uint32_t row_step, bool is_bigendian, bool is_dense)
{
  CloudLayout layout{{}, width, height, point_step, row_step, is_bigendian, is_dense};
  for (const auto& [name, offset, datatype, count] : fields)
    layout.fields.push_back(PointField{name, offset, datatype, count});
  return layout;
}

// A bytes object of `size` bytes whose contents the caller fills before Python sees it.
inline py::object newBytes(std::size_t size)
{
  PyObject* raw = PyBytes_FromStringAndSize(nullptr, Py_ssize_t(size));
  if (!raw)
    throw py::error_already_set();
  return py::reinterpret_steal<py::object>(raw);
}

// Shrinks a fresh bytes object in place (no copy of the kept bytes on glibc).
inline py::bytes shrinkBytes(py::object bytes, std::size_t size)
{
  if (std::size_t(PyBytes_GET_SIZE(bytes.ptr())) == size)
    return py::reinterpret_borrow<py::bytes>(bytes);
  PyObject* raw = bytes.release().ptr();
  if (_PyBytes_Resize(&raw, Py_ssize_t(size)) != 0)
    throw py::error_already_set();
  return py::reinterpret_steal<py::bytes>(raw);
}

inline uint8_t* bytesData(const py::object& bytes) { return reinterpret_cast<uint8_t*>(PyBytes_AS_STRING(bytes.ptr())); }

// The output bytes of one crop, filled by the core, then shrunk to what it wrote.
class CropBuffers
{
public:
  CropBuffers(std::size_t size, bool with_removed)
    : out_(newBytes(size)), removed_(with_removed ? newBytes(size) : py::none())
  {
  }
  uint8_t* out() const { return bytesData(out_); }
  uint8_t* removed() const { return removed_.is_none() ? nullptr : bytesData(removed_); }

  // data, width, height, row_step, is_dense, removed_count, removed_data (None without removed).
  py::dict result(const CropResult& r)
  {
    py::dict d;
    d["data"] = shrinkBytes(std::move(out_), r.data_size);
    d["width"] = r.width;
    d["height"] = r.height;
    d["row_step"] = r.row_step;
    d["is_dense"] = r.is_dense;
    d["removed_count"] = r.removed_points;
    d["removed_data"] = removed_.is_none() ? py::none() : py::object(shrinkBytes(std::move(removed_), r.removed_data_size));
    return d;
  }

private:
  py::object out_, removed_;
};

// A serialized sensor_msgs/PointCloud2 (ROS 1 wire format: little-endian, uint32 lengths) written
// again with the filtered points: the core writes them where the input's lay, every other byte is
// copied as it was, and the shape, the data's length and is_dense are set from the crop. filter_bag
// writes gigabytes of clouds; joined in Python, each would be copied once more. shape_at: where
// height, width start; steps_at: where is_bigendian, point_step, row_step start (the data's length
// and bytes follow, then is_dense).
class SerializedCloud
{
public:
  SerializedCloud(const ByteView& in, std::size_t shape_at, std::size_t steps_at)
    : in_(in), shape_at_(shape_at), data_at_(steps_at + 13)
  {
    if (shape_at + 8 > steps_at || data_at_ + 1 > in.size())
      throw py::value_error("the offsets do not fit the serialized cloud");
    if (readU32(in.data() + steps_at + 9) != dataSize())
      throw py::value_error("the serialized cloud's data length does not match its size");
    out_ = newBytes(in.size());
  }
  const uint8_t* inData() const { return in_.data() + data_at_; }
  std::size_t dataSize() const { return in_.size() - data_at_ - 1; }
  uint8_t* outData() const { return bytesData(out_) + data_at_; }

  py::bytes finish(const CropResult& r)
  {
    uint8_t* out = bytesData(out_);
    std::memcpy(out, in_.data(), data_at_);
    writeU32(out + shape_at_, r.height);
    writeU32(out + shape_at_ + 4, r.width);
    writeU32(out + data_at_ - 8, r.row_step);
    writeU32(out + data_at_ - 4, uint32_t(r.data_size));
    out[data_at_ + r.data_size] = r.is_dense ? 1 : 0;
    return shrinkBytes(std::move(out_), data_at_ + r.data_size + 1);
  }

private:
  static uint32_t readU32(const uint8_t* p)
  {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
  }
  static void writeU32(uint8_t* p, uint32_t v)
  {
    for (int k = 0; k < 4; ++k)
      p[k] = uint8_t(v >> (8 * k));
  }
  const ByteView& in_;
  std::size_t shape_at_, data_at_;
  py::object out_;
};

}  // namespace python
}  // namespace aabb_body_filter
