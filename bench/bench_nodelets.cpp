// Nodelets for the nodelet benchmark, all in one manager:
//  - bench/CloudSource publishes the Ouster 2048x128 cloud (by pointer) and its AABB at ~rate Hz,
//    on ~phases topics one after another, ~seconds each, logging each phase's wall-clock span;
//  - bench/PclCropBox does what pcl_ros's CropBox nodelet does: PointCloud2 -> pcl::PCLPointCloud2
//    -> pcl::CropBox (setTransform box <- cloud from tf2, negative, keep organized) -> PointCloud2;
//  - bench/LatencySink logs, for each of ~topics, the latency from stamp to arrival once a phase ends.
#include <algorithm>
#include <map>
#include <vector>

#include <nodelet/nodelet.h>
#include <pcl/filters/crop_box.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "aabb_body_filter/AABB.h"
#include "lidar_clouds.hpp"

namespace bench
{
class CloudSource : public nodelet::Nodelet
{
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.getParam("phases", phases_);
    pnh.param("seconds", seconds_, 6.0);
    double rate = pnh.param("rate", 10.0);
    const LidarCloud c = makeCloud(true, 2048, 128);
    cloud_ = boost::make_shared<sensor_msgs::PointCloud2>();
    cloud_->header.frame_id = "lidar_link";
    cloud_->width = c.layout.width;
    cloud_->height = c.layout.height;
    cloud_->point_step = c.layout.point_step;
    cloud_->row_step = c.layout.row_step;
    cloud_->is_dense = true;
    for (const auto& f : c.layout.fields)
    {
      sensor_msgs::PointField pf;
      pf.name = f.name, pf.offset = f.offset, pf.datatype = f.datatype, pf.count = f.count;
      cloud_->fields.push_back(pf);
    }
    cloud_->data = c.data;
    const aabb_body_filter::Box box = bodyBox();
    aabb_.header.frame_id = "base_link";
    aabb_.aabb_min.x = box.min.x(), aabb_.aabb_min.y = box.min.y(), aabb_.aabb_min.z = box.min.z();
    const Eigen::Vector3d size = box.max - box.min;
    aabb_.aabb_size.x = size.x(), aabb_.aabb_size.y = size.y(), aabb_.aabb_size.z = size.z();
    for (const auto& topic : phases_)
      pubs_.push_back(nh.advertise<sensor_msgs::PointCloud2>(topic, 1));
    aabb_pub_ = nh.advertise<aabb_body_filter::AABB>("aabb", 10);
    start_ = ros::WallTime::now() + ros::WallDuration(3.0);  // subscribers connect meanwhile
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), &CloudSource::tick, this);
  }

  void tick(const ros::WallTimerEvent&)
  {
    const double t = (ros::WallTime::now() - start_).toSec();
    if (t < 0)
      return;
    const std::size_t phase = std::size_t(t / seconds_);
    if (phase != current_)
    {
      if (current_ < phases_.size())
        NODELET_INFO("BENCH_PHASE %s end %.6f", phases_[current_].c_str(), ros::WallTime::now().toSec());
      if (phase < phases_.size())
        NODELET_INFO("BENCH_PHASE %s start %.6f", phases_[phase].c_str(), ros::WallTime::now().toSec());
      else
        NODELET_INFO("BENCH_DONE");
      current_ = phase;
    }
    if (phase >= phases_.size())
      return;
    // A new message each time: subscribers may still hold the previous one.
    auto msg = boost::make_shared<sensor_msgs::PointCloud2>(*cloud_);
    msg->header.stamp = ros::Time::now();
    aabb_.header.stamp = msg->header.stamp;
    aabb_pub_.publish(aabb_);
    pubs_[phase].publish(sensor_msgs::PointCloud2ConstPtr(msg));
  }

  std::vector<std::string> phases_;
  double seconds_ = 6.0;
  std::size_t current_ = std::size_t(-1);
  sensor_msgs::PointCloud2Ptr cloud_;
  aabb_body_filter::AABB aabb_;
  std::vector<ros::Publisher> pubs_;
  ros::Publisher aabb_pub_;
  ros::WallTime start_;
  ros::WallTimer timer_;
};

class PclCropBox : public nodelet::Nodelet
{
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    const aabb_body_filter::Box box = bodyBox();
    crop_.setMin(Eigen::Vector4f(box.min.x(), box.min.y(), box.min.z(), 1));
    crop_.setMax(Eigen::Vector4f(box.max.x(), box.max.y(), box.max.z(), 1));
    crop_.setNegative(true);
    crop_.setKeepOrganized(true);
    pub_ = nh.advertise<sensor_msgs::PointCloud2>("cloud_out", 2);
    sub_ = nh.subscribe("cloud_in", 1, &PclCropBox::onCloud, this);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    geometry_msgs::TransformStamped tf;
    try
    {
      tf = tf_buffer_->lookupTransform("base_link", msg->header.frame_id, msg->header.stamp, ros::Duration(0.1));
    }
    catch (const tf2::TransformException& e)
    {
      NODELET_WARN_THROTTLE(5, "%s", e.what());
      return;
    }
    auto in = std::make_shared<pcl::PCLPointCloud2>();
    pcl_conversions::toPCL(*msg, *in);
    crop_.setTransform(Eigen::Affine3f(tf2::transformToEigen(tf.transform).matrix().cast<float>()));
    crop_.setInputCloud(in);
    pcl::PCLPointCloud2 out;
    crop_.filter(out);
    auto ros_out = boost::make_shared<sensor_msgs::PointCloud2>();
    pcl_conversions::fromPCL(out, *ros_out);
    pub_.publish(sensor_msgs::PointCloud2ConstPtr(ros_out));
  }

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  pcl::CropBox<pcl::PCLPointCloud2> crop_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

class LatencySink : public nodelet::Nodelet
{
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    std::vector<std::string> topics;
    getPrivateNodeHandle().getParam("topics", topics);
    for (const auto& topic : topics)
      subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
          topic, 5, [this, topic](const sensor_msgs::PointCloud2::ConstPtr& m) { onCloud(topic, m); }));
    timer_ = nh.createWallTimer(ros::WallDuration(0.5), &LatencySink::flush, this);
  }

  void onCloud(const std::string& topic, const sensor_msgs::PointCloud2::ConstPtr& m)
  {
    const double latency = (ros::Time::now() - m->header.stamp).toSec();
    std::lock_guard<std::mutex> lock(mutex_);
    samples_[topic].push_back(latency);
    last_[topic] = ros::WallTime::now();
  }

  void flush(const ros::WallTimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [topic, values] : samples_)
    {
      if (values.empty() || (ros::WallTime::now() - last_[topic]).toSec() < 2.0)
        continue;
      std::sort(values.begin(), values.end());
      NODELET_INFO("BENCH_LATENCY %s count %zu median_ms %.3f p95_ms %.3f", topic.c_str(), values.size(),
                   1e3 * values[values.size() / 2], 1e3 * values[std::min(values.size() - 1, values.size() * 95 / 100)]);
      values.clear();
    }
  }

  std::vector<ros::Subscriber> subs_;
  std::map<std::string, std::vector<double>> samples_;
  std::map<std::string, ros::WallTime> last_;
  std::mutex mutex_;
  ros::WallTimer timer_;
};

}  // namespace bench

PLUGINLIB_EXPORT_CLASS(bench::CloudSource, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(bench::PclCropBox, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(bench::LatencySink, nodelet::Nodelet)
