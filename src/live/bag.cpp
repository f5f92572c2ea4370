#include "mdesc/live/bag.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#ifdef MDESC_HAVE_ROSBAG
#include "ros_plugin.hpp"
#endif

namespace mdesc::live {

BagTopics bag_topics(const BagOptions& o) {
  const std::string driver = "/" + o.robot + "_driver/";
  return {.command = o.prefix + "command",
          .velocity = driver + "in/cartesian_velocity",
          .pose = driver + "out/tool_pose",
          .intention = o.prefix + "intention",
          .frame_id = o.robot + "_link_base"};
}

bool built_with_rosbag() {
#ifdef MDESC_HAVE_ROSBAG
  return true;
#else
  return false;
#endif
}

#ifdef MDESC_HAVE_ROSBAG

struct BagRecorder::Impl {
  std::unique_ptr<detail::bag_bridge::BagWriter> writer;
  std::optional<std::int64_t> epoch_ns;   ///< Unix time of t = 0
  detail::bag_bridge::CycleMessages msg;  ///< reused: no allocation per cycle once warm
};

namespace {
std::array<double, 6> six(const Twist& v) {
  return {v.v_B.x(), v.v_B.y(), v.v_B.z(), v.w_B.x(), v.w_B.y(), v.w_B.z()};
}
}  // namespace

diag::Expected<std::unique_ptr<BagRecorder>> BagRecorder::open(const std::string& path,
                                                               const BagOptions& options) {
  const BagTopics t = bag_topics(options);
  const auto& plugin = detail::load_ros_plugin();
  if (!plugin) return plugin.error();
  const auto open_bag = (*plugin)->open_bag;
  if (!open_bag)
    return diag::failure(diag::DiagId::DeviceUnavailable,
                         "the ROS plugin was built without rosbag_storage");
  auto writer = detail::call_plugin(diag::DiagId::FileUnavailable, [&] {
    return open_bag(path, {t.command, t.velocity, t.pose, t.intention, t.frame_id});
  });
  if (!writer) return std::move(writer).error();
  auto impl = std::make_unique<Impl>();
  impl->writer = std::move(*writer);
  return std::unique_ptr<BagRecorder>(new BagRecorder(std::move(impl)));
}

diag::Status BagRecorder::record(const CycleRecord& c, std::string_view intention_line) {
  if (!written_) return written_;
  Impl& d = *impl_;
  const auto t_ns = static_cast<std::int64_t>(std::llround(c.input.t * 1e9));
  if (!d.epoch_ns) {
    const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::system_clock::now().time_since_epoch());
    d.epoch_ns = now.count() - t_ns;
  }
  auto& m = d.msg;
  m.stamp_ns = *d.epoch_ns + t_ns;
  m.command = six(c.requested);
  m.velocity = six(c.input.velocity);
  m.have_pose = c.pose_valid;
  const Pose& pose = c.input.pose;
  m.p = {pose.p_BE.x(), pose.p_BE.y(), pose.p_BE.z()};
  m.q = {pose.q_BE.x(), pose.q_BE.y(), pose.q_BE.z(), pose.q_BE.w()};
  m.intention.assign(intention_line);
  written_ = detail::call_plugin(diag::DiagId::FileUnavailable, [&d] { d.writer->write(d.msg); });
  if (!written_) return written_;
  ++cycles_;
  return {};
}

diag::Status BagRecorder::close() {
  return detail::call_plugin(diag::DiagId::FileUnavailable, [this] { impl_->writer->close(); });
}

#else

struct BagRecorder::Impl {};

namespace {
diag::Diagnostic no_rosbag() {
  return diag::failure(diag::DiagId::DeviceUnavailable,
                       "this mdesc was built without ROS 1's rosbag_storage (Debian: "
                       "librosbag-storage-dev, see scripts/deps.sh)");
}
}  // namespace

diag::Expected<std::unique_ptr<BagRecorder>> BagRecorder::open(const std::string&,
                                                               const BagOptions&) {
  return no_rosbag();
}

// Never called: open() makes no recorder in this build.
diag::Status BagRecorder::record(const CycleRecord&, std::string_view) { return no_rosbag(); }
diag::Status BagRecorder::close() { return {}; }

#endif

BagRecorder::BagRecorder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagRecorder::~BagRecorder() { static_cast<void>(close()); }  // a failure here has no one to tell

}  // namespace mdesc::live
