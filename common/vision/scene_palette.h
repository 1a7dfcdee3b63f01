// scene_palette.h: the colours the camera renderer paints (BGR, 8 bit per channel) and the
// noise model reuses for occluders. They are chosen for the blob detector's colour rule
// (blob_detector.h: a colour is "red" when R exceeds both G and B by a margin, "blue" when B
// exceeds both R and G): red and blue have margins of 180 and 140, far above the rule's 60
// even under vision_noise's pixel noise (sigma 4 levels); sky grey and field green have none.
// Other robots on the field are yellow: red and green both bright, blue dark, so R - max(G,
// B) = 10 and B - max(G, R) < 0: neither red nor blue; the detector's yellow rule
// (min(R, G) - B above the margin) sees them with a margin of 210, and no other colour here
// passes it (field green's R = 60 and the sky's margin 0 fail it).
#pragma once

#include <opencv2/core.hpp>

namespace vbrl::palette {

inline const cv::Scalar kSky{170, 170, 170};    // grey wall / sky above the horizon
inline const cv::Scalar kField{50, 150, 60};    // green carpet below the horizon
inline const cv::Scalar kGoal{200, 60, 20};     // blue: B - max(G, R) = 140
inline const cv::Scalar kBall{30, 30, 210};     // red:  R - max(G, B) = 180
inline const cv::Scalar kRobot{10, 220, 230};   // yellow: min(R, G) - B = 210
// The field's white lines (field_lines.h): no dominant channel, so neither red, blue nor
// yellow; every channel above the detector's white level (kLineMinLevel, 200) by 35.
inline const cv::Scalar kLine{235, 235, 235};

}  // namespace vbrl::palette
