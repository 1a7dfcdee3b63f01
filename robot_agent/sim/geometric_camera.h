// geometric_camera.h: the fast vision mode. The image features the blob detector would find
// in the rendered frame, computed analytically from the same clipped polygons
// (scene_projection.h) without drawing a pixel. Used by sim_agent --vision geometric for
// training, and by the agreement test against render + detect.
//
// Ball: the features of its silhouette polygon B. Goal: the goal polygon G minus the part the
// ball hides, G n B (the ball is nearer for every ball on the field). Areas, first moments
// and end-strip areas are additive, so the visible goal's are G's minus those of G n B. Its
// horizontal extent is that of G \ B: G's, unless the ball covers a whole end column of G,
// in which case the extent starts where G's columns stop being covered (found by
// bisection). This matches the detector, which takes the goal as the union of all its blue
// pieces (the ball may cut it in two). The ball's end-strip heights are left 0: no state
// reads them (the goal's give its orientation). About 0.1 microsecond per call (bench_sim), no allocation.
//
// Other robots (scene_projection.h) hide whole columns of what stands behind them: the
// ball where they are in front of it, the goal everywhere. The visible columns are the
// complement of those column intervals, a few vertical strips, and each object is cut into
// its pieces in them. Ball: the largest piece holding a pixel column's centre (the
// detector's largest red blob: the strips are separated by yellow columns). Goal: the pieces of at least kMinBlobAreaPx2 (the
// detector drops smaller blue blobs) and wide enough to hold a pixel column's centre (the
// renderer paints no pixel of a thinner sliver), each minus the ball as above; areas and moments add
// over the pieces, the extent runs from the first piece's first visible column to the last
// piece's last one. Robots (the yellow blob): nearest first, each cut by the columns of the
// nearer ones (a nearer box hides every row of a farther one in its columns, the camera's
// height 5 lying between the floor and the boxes' tops) and, when it stands behind the ball, by
// the ball, as the goal's pieces are; the pieces' union is the blob, its extent from the
// leftmost piece to the rightmost. Exact for one other robot (the keeper); with several,
// depth is ordered by the distance to each box's centre.
#pragma once

#include <span>

#include "common/camera.h"
#include "common/image_features.h"
#include "common/pose.h"

namespace vbrl {

ImageFeatures geometric_features(const CameraConfig& config, const RobotPose& robot,
                                 double ball_x, double ball_y);
// The same seen from a camera already placed: the simulator's, placed with the heading's
// cos and sin its physics carries (SimWorld::robot_trig()), so the frame takes no sine.
ImageFeatures geometric_features(const CameraView& view, double ball_x, double ball_y);
// With other robots on the field (their poses, field frame); no others gives the above.
ImageFeatures geometric_features(const CameraConfig& config, const RobotPose& robot, double ball_x, double ball_y,
                                 std::span<const RobotPose> others);

}  // namespace vbrl
