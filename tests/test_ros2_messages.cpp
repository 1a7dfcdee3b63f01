// test_ros2_messages.cpp: the ROS 2 side of vbrl without a network: ROS 2 topic names to DDS
// topics (and the names refused), the generated types under rmw_cyclonedds' names, the nine
// wheel commands as Twist and back, and the images: each encoding real_agent reads decoded to
// the right colours (the emulator's encoder on one side, the camera's decoder on the other), and
// every malformed image refused with its reason.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "robot_agent/emulator/ros2_image_encoder.h"
#include "robot_agent/real/ros2_camera.h"
#include "robot_agent/real/ros2_image.h"
#include "robot_agent/real/ros2_topics.h"
#include "robot_agent/real/twist_drive.h"

namespace vbrl {
namespace {

TEST(Ros2Names, ATopicIsItsRos2NameUnderRt) {
  EXPECT_EQ(ros2::dds_topic("/camera/image_raw"), "rt/camera/image_raw");
  EXPECT_EQ(ros2::dds_topic("cmd_vel"), "rt/cmd_vel");
  EXPECT_EQ(ros2::dds_topic("/robot_1/camera/image_raw/compressed"), "rt/robot_1/camera/image_raw/compressed");
}

TEST(Ros2Names, NamesNoRos2NodeWouldAcceptAreRefusedWithTheReason) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "empty"},          {"/", "empty"},          {"/camera//image", "empty token"}, {"/2d/image", "digit"},
      {"/camera/", "ends in"}, {"~/image", "substitution"}, {"/cam era", "' '"},           {"/a__b", "reserved"}};
  for (const auto& [name, why] : bad) {
    try {
      ros2::dds_topic(name);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << name << ": " << e.what();
    }
  }
}

TEST(Ros2Types, TheGeneratedTypesCarryRmwCycloneddsNames) {
  EXPECT_STREQ(dds::TypeTraits<ros2::Image>::descriptor()->m_typename, "sensor_msgs::msg::dds_::Image_");
  EXPECT_STREQ(dds::TypeTraits<ros2::CompressedImage>::descriptor()->m_typename, "sensor_msgs::msg::dds_::CompressedImage_");
  EXPECT_STREQ(dds::TypeTraits<ros2::Twist>::descriptor()->m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(dds::TypeTraits<ros2::Odometry>::descriptor()->m_typename, "nav_msgs::msg::dds_::Odometry_");
  // ROS 2's Header (no seq) with builtin_interfaces/Time (int32 sec, uint32 nanosec), not ROS 1's.
  std_msgs_msg_dds__Header_ h{};
  static_assert(std::is_same_v<decltype(h.stamp.sec), int32_t> && std::is_same_v<decltype(h.stamp.nanosec), uint32_t>);
  EXPECT_EQ(sizeof h, sizeof(builtin_interfaces_msg_dds__Time_) + sizeof(char*));
}

TEST(TwistDrive, TheNineActionsAreTheDifferentialDriveKinematics) {
  const TwistConfig c;  // 0.16 m, 0.22 m/s
  const auto twist = [&](const char* label) { return twist_for(wheel_command(*parse_action_label(label)), c); };
  EXPECT_DOUBLE_EQ(twist("FF").linear.x, 0.22);
  EXPECT_DOUBLE_EQ(twist("FF").angular.z, 0.0);
  EXPECT_DOUBLE_EQ(twist("BB").linear.x, -0.22);
  EXPECT_DOUBLE_EQ(twist("FB").linear.x, 0.0);
  EXPECT_DOUBLE_EQ(twist("FB").angular.z, -2.75);  // spin right: clockwise seen from above, 2 V / b
  EXPECT_DOUBLE_EQ(twist("BF").angular.z, 2.75);
  EXPECT_DOUBLE_EQ(twist("SF").linear.x, 0.11);    // right wheel only: forward at V / 2, turning left at V / b
  EXPECT_DOUBLE_EQ(twist("SF").angular.z, 1.375);
  EXPECT_TRUE(is_zero(twist("SS")));
  for (int a = 0; a < kNumActions; ++a) {
    const std::optional<WheelCommand> back = wheels_for(twist_for(wheel_command(a), c), c);
    ASSERT_TRUE(back);
    EXPECT_EQ(action_index(*back), a) << action_label(a);
  }
}

TEST(TwistDrive, AForeignTwistIsRoundedAndANonFiniteOneRefused) {
  const TwistConfig c;
  ros2::Twist t{};
  t.linear.x = 0.05;  // a slow creep: less than half the top speed on both wheels
  EXPECT_EQ(action_label(action_index(*wheels_for(t, c))), "SS");
  t.linear.x = 0.2;
  t.angular.z = 0.3;  // forward, bending left a little: both wheels still nearer +V
  EXPECT_EQ(action_label(action_index(*wheels_for(t, c))), "FF");
  t.angular.z = std::nan("");
  EXPECT_FALSE(wheels_for(t, c));
  EXPECT_THROW(check_twist_config({0.0, 0.22}), std::invalid_argument);
  EXPECT_THROW(check_twist_config({0.16, -1.0}), std::invalid_argument);
}

// A frame of four colour blocks (each 8 pixels wide, so chroma sharing stays inside a block).
cv::Mat blocks() {
  cv::Mat bgr(16, 32, CV_8UC3);
  const cv::Vec3b colours[4] = {{40, 40, 200}, {200, 60, 40}, {60, 180, 60}, {230, 230, 230}};
  for (int x = 0; x < 32; ++x) bgr.col(x).setTo(cv::Scalar(colours[x / 8][0], colours[x / 8][1], colours[x / 8][2]));
  return bgr;
}

double worst_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double worst = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &worst);
  return worst;
}

TEST(Ros2Image, EveryEncodingTheEmulatorWritesDecodesToTheSameColours) {
  const cv::Mat bgr = blocks();
  for (const std::string& encoding : kEmulatorEncodings) {
    EncodedImage e;
    encode_raw(bgr, encoding, e);
    const cv::Mat back = bgr_from(e.image);
    ASSERT_EQ(back.size(), bgr.size()) << encoding;
    const bool yuv = encoding != "bgr8" && encoding != "rgb8";
    EXPECT_LE(worst_difference(back, bgr), yuv ? 3.0 : 0.0) << encoding;  // 4:2:2 rounds each of Y, Cb, Cr once
  }
}

TEST(Ros2Image, RgbIsSwappedIntoBgrAndAPaddedRowIsRead) {
  cv::Mat rgb(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  std::vector<std::uint8_t> data(2 * 12, 0);  // step 12 > 3 x 3: three bytes of padding a row
  for (int y = 0; y < 2; ++y) std::copy(rgb.ptr(y), rgb.ptr(y) + 9, data.begin() + 12 * y);
  ros2::Image image{};
  image.width = 3;
  image.height = 2;
  image.step = 12;
  std::string encoding = "rgb8";
  image.encoding = encoding.data();
  image.data = {std::uint32_t(data.size()), std::uint32_t(data.size()), data.data(), false};
  const cv::Mat bgr = bgr_from(image);
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 2), cv::Vec3b(30, 20, 10));
}

// The reason bgr_from gives for `image`; empty when it is accepted.
template <typename Message>
std::string refusal(const Message& m) {
  try {
    bgr_from(m);
    return {};
  } catch (const ImageRefused& e) {
    return e.what();
  }
}

TEST(Ros2Image, AnImageWhoseSizesDoNotAddUpIsRefused) {
  EncodedImage e;
  encode_raw(blocks(), "bgr8", e);
  ros2::Image wrong = e.image;
  wrong.height += 1;  // the data holds 16 rows, not 17
  EXPECT_NE(refusal(wrong).find("bytes of data, step x height is"), std::string::npos) << refusal(wrong);
  wrong = e.image;
  wrong.step = 3 * 32 - 1;
  EXPECT_NE(refusal(wrong).find("less than a row"), std::string::npos) << refusal(wrong);
  wrong = e.image;
  wrong.width = 0;
  EXPECT_NE(refusal(wrong).find("each side must be"), std::string::npos) << refusal(wrong);
  encode_raw(blocks(), "yuyv", e);
  wrong = e.image;
  wrong.width = 31;  // and step 64: an odd 4:2:2 width
  EXPECT_NE(refusal(wrong).find("must be even"), std::string::npos) << refusal(wrong);
}

TEST(Ros2Image, AnEncodingVbrlDoesNotReadIsRefusedByName) {
  EncodedImage e;
  encode_raw(blocks(), "bgr8", e);
  for (std::string encoding : {"bayer_rggb8", "16UC1", "", "BGR8"}) {
    ros2::Image other = e.image;
    other.encoding = encoding.data();
    EXPECT_NE(refusal(other).find("\"" + encoding + "\" is not one vbrl reads"), std::string::npos) << refusal(other);
  }
}

TEST(Ros2Image, AJpegIsDecodedAndACorruptOneIsRefused) {
  std::vector<unsigned char> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", blocks(), jpeg));
  EncodedImage e;
  encode_compressed(jpeg, e);
  EXPECT_EQ(refusal(e.compressed), "");
  EXPECT_EQ(worst_difference(bgr_from(e.compressed), cv::imdecode(jpeg, cv::IMREAD_COLOR)), 0.0);  // the picture the MJPEG path sees

  std::vector<unsigned char> truncated(jpeg.begin(), jpeg.begin() + std::ptrdiff_t(jpeg.size() / 2));
  encode_compressed(truncated, e);
  EXPECT_NE(refusal(e.compressed).find("truncated"), std::string::npos) << refusal(e.compressed);

  std::vector<unsigned char> garbage(600, 0x5A);  // the two markers around no JPEG at all
  garbage[0] = 0xFF, garbage[1] = 0xD8, garbage[598] = 0xFF, garbage[599] = 0xD9;
  encode_compressed(garbage, e);
  EXPECT_NE(refusal(e.compressed).find("do not decode"), std::string::npos) << refusal(e.compressed);

  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", blocks(), png));
  encode_compressed(png, e);  // says "jpeg" but holds a PNG
  EXPECT_NE(refusal(e.compressed).find("do not start as a JPEG"), std::string::npos) << refusal(e.compressed);
  std::string format = "png";
  e.compressed.format = format.data();
  EXPECT_EQ(refusal(e.compressed), "");
  EXPECT_EQ(worst_difference(bgr_from(e.compressed), blocks()), 0.0);
  format = "tiff";
  EXPECT_NE(refusal(e.compressed).find("neither jpeg nor png"), std::string::npos) << refusal(e.compressed);
}

TEST(Ros2Camera, TheImageTypeFollowsImageTransportsNamingUnlessGiven) {
  EXPECT_EQ(image_kind("auto", "/camera/image_raw"), ImageKind::kRaw);
  EXPECT_EQ(image_kind("auto", "/camera/image_raw/compressed"), ImageKind::kCompressed);
  EXPECT_EQ(image_kind("raw", "/camera/image_raw/compressed"), ImageKind::kRaw);
  EXPECT_EQ(image_kind("compressed", "/camera/jpeg"), ImageKind::kCompressed);
  EXPECT_THROW(image_kind("theora", "/camera"), std::invalid_argument);
}

}  // namespace
}  // namespace vbrl
