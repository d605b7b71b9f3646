// Times cropCloud against one memcpy of the same buffer and pcl::CropBox<pcl::PCLPointCloud2>,
// in the same run, and prints the ratios. Given an output folder (argv[1]), also writes each
// cloud (<name>.bin), its layout and the figures (core.json) there for the Python benchmark.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>

#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/filter_config.hpp"
#include "core/pcl_crop_box.hpp"
#include "lidar_clouds.hpp"

namespace
{
double medianSeconds(int repetitions, const std::function<void()>& work)
{
  work();  // warm-up: page faults, caches
  std::vector<double> times;
  for (int i = 0; i < repetitions; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

struct Figures
{
  std::string name;
  double memcpy_s, core_s, pcl_s;
  std::size_t core_removed, pcl_kept_points, points;
  std::string layout_json;
};

std::string layoutJson(const aabb_body_filter::CloudLayout& l)
{
  std::string fields;
  for (const auto& f : l.fields)
    fields += std::string(fields.empty() ? "" : ", ") + "[\"" + f.name + "\", " + std::to_string(f.offset) + ", " +
              std::to_string(f.datatype) + ", " + std::to_string(f.count) + "]";
  return "{\"fields\": [" + fields + "], \"width\": " + std::to_string(l.width) + ", \"height\": " +
         std::to_string(l.height) + ", \"point_step\": " + std::to_string(l.point_step) + ", \"row_step\": " +
         std::to_string(l.row_step) + "}";
}

std::string boxJson(const aabb_body_filter::Box& b)
{
  std::string m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      m += (m.empty() ? "" : ", ") + std::to_string(b.box_from_cloud.matrix()(i, j));
  return "{\"min\": [" + std::to_string(b.min.x()) + ", " + std::to_string(b.min.y()) + ", " +
         std::to_string(b.min.z()) + "], \"max\": [" + std::to_string(b.max.x()) + ", " + std::to_string(b.max.y()) +
         ", " + std::to_string(b.max.z()) + "], \"box_from_cloud\": [" + m + "]}";
}

Figures run(const std::string& name, const bench::LidarCloud& cloud, int repetitions, const char* out_dir)
{
  if (out_dir)
    std::ofstream(std::string(out_dir) + "/" + name + ".bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(cloud.data.data()), std::streamsize(cloud.data.size()));
  using namespace aabb_body_filter;
  const std::vector<Box> boxes{bench::bodyBox()};
  std::vector<uint8_t> out(cloud.data.size()), copy(cloud.data.size());
  const bool organized = cloud.layout.height > 1;

  Figures f{name, 0, 0, 0, 0, 0, cloud.layout.pointCount(), layoutJson(cloud.layout)};
  f.memcpy_s = medianSeconds(repetitions, [&] { std::memcpy(copy.data(), cloud.data.data(), cloud.data.size()); });
  CropResult result;
  f.core_s = medianSeconds(repetitions, [&] {
    result = cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, boxes, CropOptions{}, out.data());
  });
  f.core_removed = result.removed_points;

  const auto pcl_in = toPclCloud(cloud.data.data(), cloud.data.size(), cloud.layout);
  pcl::PCLPointCloud2 pcl_out;
  f.pcl_s = medianSeconds(repetitions, [&] { pclCropBox(pcl_in, boxes[0], true, organized, pcl_out); });
  f.pcl_kept_points = std::size_t(pcl_out.width) * pcl_out.height;
  return f;
}
// The same cloud against the body box and against a box of parts (30 link boxes, or 30 exact
// shapes), as a ratio.
struct LinkFigures
{
  double one_box_s, links_s;
  std::size_t one_box_removed, links_removed, points;
};

LinkFigures runLinkBoxes(const bench::LidarCloud& cloud, int repetitions, const aabb_body_filter::Box& parts,
                         const aabb_body_filter::CropOptions& options = {})
{
  using namespace aabb_body_filter;
  const std::vector<Box> one{bench::bodyBox()}, links{parts};
  std::vector<uint8_t> out(cloud.data.size());
  LinkFigures f{0, 0, 0, 0, cloud.layout.pointCount()};
  CropResult r;
  f.one_box_s = medianSeconds(repetitions, [&] {
    r = cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, one, CropOptions{}, out.data());
  });
  f.one_box_removed = r.removed_points;
  f.links_s = medianSeconds(repetitions, [&] {
    r = cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, links, options, out.data());
  });
  f.links_removed = r.removed_points;
  return f;
}
}  // namespace

int main(int argc, char** argv)
{
  const Figures all[] = {
      run("ouster_os1_128_2048x128_organized", bench::makeCloud(true, 2048, 128), 40, argc > 1 ? argv[1] : nullptr),
      run("velodyne_vlp16_28800_packed", bench::makeCloud(false, 1800, 16), 400, argc > 1 ? argv[1] : nullptr),
  };
  std::printf("%-36s %9s %9s %9s %11s %10s %9s\n", "cloud", "memcpy", "core", "pcl", "core/memcpy", "pcl/core",
              "removed");
  std::string json = "{\"box\": " + boxJson(bench::bodyBox());
  for (const Figures& f : all)
  {
    std::printf("%-36s %7.3fms %7.3fms %7.3fms %10.2fx %9.1fx %8.1f%%\n", f.name.c_str(), f.memcpy_s * 1e3,
                f.core_s * 1e3, f.pcl_s * 1e3, f.core_s / f.memcpy_s, f.pcl_s / f.core_s,
                100.0 * f.core_removed / f.points);
    json += ", \"" + f.name + "\": {\"layout\": " + f.layout_json + ", \"memcpy_s\": " + std::to_string(f.memcpy_s) +
            ", \"core_s\": " + std::to_string(f.core_s) + ", \"pcl_s\": " + std::to_string(f.pcl_s) + "}";
  }
  std::printf("(pcl::CropBox kept %zu of %zu points in the organized cloud, %zu of %zu in the packed one)\n",
              all[0].pcl_kept_points, all[0].points, all[1].pcl_kept_points, all[1].points);
  const bench::LidarCloud ouster = bench::makeCloud(true, 2048, 128);
  for (const auto& [what, parts] : {std::make_pair("30 link boxes", bench::bodyLinkBoxes()),
                                    std::make_pair("30 exact shapes", bench::bodyShapes())})
  {
    const LinkFigures links = runLinkBoxes(ouster, 40, parts);
    std::printf("ouster 2048x128 against %s: %.3f ms vs one box %.3f ms: %.2fx (removed %.2f%% vs %.2f%%)\n", what,
                links.links_s * 1e3, links.one_box_s * 1e3, links.links_s / links.one_box_s,
                100.0 * links.links_removed / links.points, 100.0 * links.one_box_removed / links.points);
  }
  // the ray test from the sensor's origin (the cloud's), as body_filter's defaults set it
  const aabb_body_filter::FilterConfig defaults;
  aabb_body_filter::CropOptions ray;
  ray.ray = defaults.rayOptions(Eigen::Vector3d::Zero());
  const LinkFigures off = runLinkBoxes(ouster, 40, bench::bodyShapes());
  const LinkFigures on = runLinkBoxes(ouster, 40, bench::bodyShapes(), ray);
  std::printf("ouster 2048x128 against 30 exact shapes with the ray test: %.3f ms vs without %.3f ms: %.2fx (removed "
              "%.2f%% vs %.2f%%)\n",
              on.links_s * 1e3, off.links_s * 1e3, on.links_s / off.links_s, 100.0 * on.links_removed / on.points,
              100.0 * off.links_removed / off.points);
  // ~crop_engine pcl: pcl::CropBox for the box stage of the same body, the same output
  aabb_body_filter::CropOptions pcl_engine = ray;
  pcl_engine.engine = aabb_body_filter::CropEngine::Pcl;
  const LinkFigures pcl = runLinkBoxes(ouster, 40, bench::bodyShapes(), pcl_engine);
  std::printf("ouster 2048x128 against 30 exact shapes with the ray test, ~crop_engine pcl: %.3f ms vs native %.3f ms: "
              "%.2fx (removed %.2f%% vs %.2f%%)\n",
              pcl.links_s * 1e3, on.links_s * 1e3, pcl.links_s / on.links_s, 100.0 * pcl.links_removed / pcl.points,
              100.0 * on.links_removed / on.points);
  if (argc > 1)
    std::ofstream(std::string(argv[1]) + "/core.json") << json << "}\n";
  return 0;
}
