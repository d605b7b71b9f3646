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
double median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Runs each of `works` in turn, `repetitions` rounds: for each, the median time (s) and the median
// of its time over the first one's in the same round. The machine's speed swings from second to
// second (a shared VM's memory most); the works of one round share its swing.
struct InTurn
{
  std::vector<double> seconds, ratio;
};
InTurn timeInTurn(int repetitions, const std::vector<std::function<void()>>& works)
{
  for (const auto& work : works)
    work();  // warm-up: page faults, caches
  std::vector<std::vector<double>> times(works.size()), ratios(works.size());
  for (int i = 0; i < repetitions; ++i)
    for (std::size_t k = 0; k < works.size(); ++k)
    {
      const auto start = std::chrono::steady_clock::now();
      works[k]();
      times[k].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      ratios[k].push_back(times[k].back() / times[0].back());
    }
  InTurn out;
  for (std::size_t k = 0; k < works.size(); ++k)
  {
    out.seconds.push_back(median(times[k]));
    out.ratio.push_back(median(ratios[k]));
  }
  return out;
}
}  // namespace

namespace
{
struct Figures
{
  std::string name;
  double memcpy_s, core_s, pcl_s;
  double core_ratio, pcl_ratio;  // core / memcpy, pcl / core, of the same rounds
  // memcpy and the core each repeated back to back: the cloud and the output stay in cache (the
  // VM's 32 MB L3 holds both), so this ratio is the core's own work over a copy's
  double warm_memcpy_s, warm_core_s;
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

  Figures f{name, 0, 0, 0, 0, 0, 0, 0, 0, 0, cloud.layout.pointCount(), layoutJson(cloud.layout)};
  CropResult result;
  const auto pcl_in = toPclCloud(cloud.data.data(), cloud.data.size(), cloud.layout);
  pcl::PCLPointCloud2 pcl_out;
  const InTurn t = timeInTurn(
      repetitions,
      {[&] { std::memcpy(copy.data(), cloud.data.data(), cloud.data.size()); },
       [&] { result = cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, boxes, CropOptions{}, out.data()); },
       [&] { pclCropBox(pcl_in, boxes[0], true, organized, pcl_out); }});
  f.memcpy_s = t.seconds[0];
  f.core_s = t.seconds[1];
  f.pcl_s = t.seconds[2];
  f.core_ratio = t.ratio[1];
  f.pcl_ratio = t.ratio[2] / t.ratio[1];
  f.warm_memcpy_s =
      timeInTurn(repetitions, {[&] { std::memcpy(copy.data(), cloud.data.data(), cloud.data.size()); }}).seconds[0];
  f.warm_core_s = timeInTurn(repetitions, {[&] {
                    cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, boxes, CropOptions{}, out.data());
                  }}).seconds[0];
  f.core_removed = result.removed_points;
  f.pcl_kept_points = std::size_t(pcl_out.width) * pcl_out.height;
  return f;
}
// The same cloud cropped two ways (a body and its options each), in turn: the second over the first.
struct Crop
{
  std::vector<aabb_body_filter::Box> boxes;
  aabb_body_filter::CropOptions options;
};
struct PairFigures
{
  double first_s, second_s, ratio;  // ratio: second / first, of the same rounds
  std::size_t first_removed, second_removed, points;
};

PairFigures runPair(const bench::LidarCloud& cloud, int repetitions, const Crop& first, const Crop& second)
{
  using namespace aabb_body_filter;
  std::vector<uint8_t> out(cloud.data.size());
  CropResult first_result, second_result;
  const auto crop = [&](const Crop& c, CropResult& r) {
    r = cropCloud(cloud.data.data(), cloud.data.size(), cloud.layout, c.boxes, c.options, out.data());
  };
  const InTurn t = timeInTurn(repetitions, {[&] { crop(first, first_result); }, [&] { crop(second, second_result); }});
  return PairFigures{t.seconds[0],
                     t.seconds[1],
                     t.ratio[1],
                     first_result.removed_points,
                     second_result.removed_points,
                     cloud.layout.pointCount()};
}

void printPair(const char* what, const char* first, const PairFigures& f)
{
  std::printf("ouster 2048x128 against %s: %.3f ms vs %s %.3f ms: %.2fx (removed %.2f%% vs %.2f%%)\n", what,
              f.second_s * 1e3, first, f.first_s * 1e3, f.ratio, 100.0 * f.second_removed / f.points,
              100.0 * f.first_removed / f.points);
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
                f.core_s * 1e3, f.pcl_s * 1e3, f.core_ratio, f.pcl_ratio,
                100.0 * f.core_removed / f.points);
    // bench_binding times the binding back to back: these are its measure
    json += ", \"" + f.name + "\": {\"layout\": " + f.layout_json + ", \"memcpy_s\": " +
            std::to_string(f.warm_memcpy_s) + ", \"core_s\": " + std::to_string(f.warm_core_s) + "}";
  }
  std::printf("(each round: memcpy, core, pcl in turn, so that each starts where the others left the caches)\n");
  for (const Figures& f : all)
    std::printf("%-36s memcpy %.3f ms, core %.3f ms, each back to back (caches warm): core/memcpy %.2fx\n",
                f.name.c_str(), f.warm_memcpy_s * 1e3, f.warm_core_s * 1e3, f.warm_core_s / f.warm_memcpy_s);
  std::printf("(pcl::CropBox kept %zu of %zu points in the organized cloud, %zu of %zu in the packed one)\n",
              all[0].pcl_kept_points, all[0].points, all[1].pcl_kept_points, all[1].points);
  const bench::LidarCloud ouster = bench::makeCloud(true, 2048, 128);
  using aabb_body_filter::CropOptions;
  const Crop one_box{{bench::bodyBox()}, CropOptions{}}, shapes{{bench::bodyShapes()}, CropOptions{}};
  printPair("30 link boxes", "one box", runPair(ouster, 40, one_box, Crop{{bench::bodyLinkBoxes()}, CropOptions{}}));
  printPair("30 exact shapes", "one box", runPair(ouster, 40, one_box, shapes));
  // the ray test from the sensor's origin (the cloud's), as body_filter's defaults set it
  Crop ray = shapes;
  ray.options.ray = aabb_body_filter::FilterConfig().rayOptions(Eigen::Vector3d::Zero());
  printPair("30 exact shapes with the ray test", "without", runPair(ouster, 40, shapes, ray));
  // ~crop_engine pcl: pcl::CropBox for the box stage of the same body, the same output
  Crop pcl_engine = ray;
  pcl_engine.options.engine = aabb_body_filter::CropEngine::Pcl;
  printPair("30 exact shapes with the ray test, ~crop_engine pcl", "native", runPair(ouster, 40, ray, pcl_engine));
  if (argc > 1)
    std::ofstream(std::string(argv[1]) + "/core.json") << json << "}\n";
  return 0;
}
