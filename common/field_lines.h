// field_lines.h: the field's white lines and the one thing a state reads of them, whether a
// line is in view near ahead (state_layout.h, lines). The lines: the four side lines (inside
// the field's edge), the half-way line, the centre circle (radius 25) and the goal area in
// front of the goal (30 deep, 30 wider than the mouth on each side), each a strip kLineWidth
// wide on the floor. The simulator's renderer paints them for layouts with lines
// (camera_renderer.h), robot_emulator with --field-lines (field_markings.h); the blob
// detector counts their pixels in the image's bottom band (blob_detector.h); the geometric
// camera integrates the same strips, projected and clipped to that band (line_band_area_px2).
//
// The band: image rows [H (1 - kLineBandFraction), H], every column. The axis is horizontal
// (camera.h), so row v sees the floor at depth Z = f h / (v - H/2): for the defaults (f 492.4
// px, h 5, H 240) the bottom row 20.5 ahead of the camera, the band's top row (180) 41 ahead:
// a line in the band is within 49 of the robot's centre, about what a robot drives in 1.5 s.
//
// Units: field units (field.h) on the floor, pixels in the image.
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "common/camera.h"

namespace vbrl {

inline constexpr double kLineWidth = 2.0;          // field units, every line
inline constexpr double kLineBandFraction = 0.25;  // the band: the image's bottom quarter
// A line counts as near when at least this much of it is in the band, pixels^2: a line
// crossing the view at the band's top (41 ahead) covers about 3 rows x 320 columns, a line
// along the heading (in view within 7 to 13 of the camera's axis) a strip 24 to 48 px wide down
// the band's 60 rows: 40 px^2 is far below both, and no other colour passes the white rule.
inline constexpr double kLineNearMinPx2 = 40.0;
// The detector's white: every channel at least this bright, 0..255 (the lines are painted
// 235 on each channel; the field's green, the sky's grey, ball, goal and robots fail it).
inline constexpr int kLineMinLevel = 200;

using FloorStrip = std::array<Eigen::Vector2d, 4>;  // a strip's corners on the floor, counter-clockwise

// Every line of the field as floor strips: 4 sides, the half-way line, 3 goal-area sides,
// then the centre circle's 36 arcs (in that order).
std::span<const FloorStrip> field_line_strips();

// First image row of the band, pixels.
inline double line_band_top_px(const CameraConfig& camera) { return camera.image_height_px * (1.0 - kLineBandFraction); }

// The area of the lines in the band as the camera at `view` sees them, the part the ball at
// (ball_x, ball_y) hides taken away, pixels^2: what the detector counts in the rendered frame.
// Strips that overlap (at the field's corners, where the goal area meets its side line) count
// twice, a few px^2. Strips beyond the band's reach are skipped before projecting
// (bench_vision's vision.line_band_area_us times it).
double line_band_area_px2(const CameraView& view, double ball_x, double ball_y);

}  // namespace vbrl
