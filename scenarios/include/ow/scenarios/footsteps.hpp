// Footstep lists for the DCM walking pattern generator (dcm_plan.hpp): the footstep type, a
// generator of regular walks (forward, turning, sideways) from an initial stance, and a validation
// that lists every problem of a footstep list at once (reach, overlapping soles, times, non-finite
// values, length) instead of throwing at the first.
//
// Frames: the world frame W (x, y on flat ground z = 0, z up); a foot pose is its sole centre in W
// and its yaw about z. A foot's own frame has x forward (toe), y to its left. SI units. Equations
// are numbered as in docs/walking.md (W1 …). Eigen only; nothing needs MuJoCo.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace ow::walking {

/// Which foot.
enum class Side { kLeft, kRight };

/// The other foot.
constexpr Side opposite(Side side) noexcept {
  return side == Side::kLeft ? Side::kRight : Side::kLeft;
}

/// "left" or "right".
const char* sideName(Side side) noexcept;

/// The index of `side` in {left, right} arrays: 0 for the left foot, 1 for the right.
constexpr std::size_t footIndex(Side side) noexcept {
  return side == Side::kLeft ? 0 : 1;
}

/// Pose of a sole on the ground.
struct FootPose {
  /// sole centre in W (m)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// heading about the z axis of W (rad), 0 = toe along +x
  double yaw = 0.0;
};

/// Both feet on the ground, e.g. the stance a walk starts from.
struct Stance {
  FootPose left{{0.0, 0.1}, 0.0};
  FootPose right{{0.0, -0.1}, 0.0};

  /// The pose of `side`.
  const FootPose& foot(Side side) const noexcept { return side == Side::kLeft ? left : right; }
  /// Mid-feet point in W (m): the mean of the two sole centres.
  Eigen::Vector2d midpoint() const noexcept { return 0.5 * (left.position + right.position); }
};

/// One step: `foot` lifts off, swings for `step_time` and lands at (position, yaw).
///
/// Timing of footstep k (docs/walking.md, *Timeline*): a double support of
/// `double_support_time`, in which the weight moves onto the other (support) foot, then a single
/// support of `step_time` on that foot while `foot` swings; `foot` lands at the end of it, and the
/// double support of footstep k + 1 begins at that instant. For footstep 0 the double support is
/// the start shift (the DCM moves from between the feet to the first support foot).
struct Footstep {
  /// the swing foot, which lands here
  Side foot = Side::kLeft;
  /// sole centre of the landed foot in W (m)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// heading of the landed foot about z of W (rad)
  double yaw = 0.0;
  /// single-support (swing) duration before the foot lands (s), > 0
  double step_time = 0.8;
  /// double-support duration before the foot lifts off (s), > 0
  double double_support_time = 0.2;
};

/// One problem found in a footstep list or a walk generator.
struct FootstepProblem {
  /// index of the footstep, or −1 for the stance, the list as a whole or a generator field
  int step = -1;
  /// the field at fault, e.g. "steps[3].position", "stance.left.yaw", "stride"
  std::string field;
  /// what was found and what was expected
  std::string message;

  /// "field: message".
  std::string toString() const { return field + ": " + message; }
};

/// Limits a footstep list must respect.
struct FootstepLimits {
  /// largest distance from the support foot's sole centre to the landing sole centre (m)
  double max_step_length = 0.45;
  /// smallest lateral distance of the landing foot to the support foot, along the support
  /// foot's y axis and on the landing foot's own side (left foot to the left) (m)
  double min_lateral_distance = 0.12;
  /// sole rectangle length along the foot's x axis (m)
  double sole_length = 0.22;
  /// sole rectangle width along the foot's y axis (m)
  double sole_width = 0.10;
  /// most footsteps a list may hold
  int max_steps = 1000;
};

/// Every problem of `steps` walked from `stance` under `limits`, in order (stance, list length,
/// then step by step); empty if there is none. Each step is checked against its support foot, the
/// latest pose of the other foot: non-finite pose or times, times ≤ 0, a landing farther than
/// max_step_length, soles that intersect, a lateral distance below min_lateral_distance (which
/// also catches crossed feet).
std::vector<FootstepProblem> validate(const Stance& stance, const std::vector<Footstep>& steps,
                                      const FootstepLimits& limits = {});

/// Regular walk: a path frame moves by (stride, lateral) in its own axes and turns by `turn` on
/// every step (W3), and each footstep lands `width`/2 to its side of the path frame.
///
/// The path frame starts at the stance's mid-feet point with the mean heading of the two feet.
/// The first swing foot is the one on the side of the turn (left for turn > 0), else on the side
/// of the lateral motion (left for lateral > 0), else the left foot. Feet alternate; after
/// `steps` steps a closing step puts the other foot beside the last one, `width` apart with the
/// same heading, so the list holds steps + 1 footsteps (none for steps = 0).
struct WalkGenerator {
  /// advancing steps, closing step not counted, 0 … 1000
  int steps = 4;
  /// forward advance of the path frame per step, along its x axis (m); a footstep lands this far
  /// ahead of the previous one
  double stride = 0.2;
  /// lateral distance between the feet's sole centres, across the path frame (m), > 0
  double width = 0.2;
  /// single-support duration of every step (s), > 0
  double step_time = 0.8;
  /// double-support duration before every step but the first (s), > 0
  double double_support_time = 0.2;
  /// double-support duration before the first step: the start shift (s), > 0
  double initial_double_support_time = 0.8;
  /// turn of the path frame per step, counter-clockwise (rad)
  double turn = 0.0;
  /// sideways advance of the path frame per step, along its y axis (m); with it the distance
  /// between the feet alternates between width − |lateral| and width + |lateral|
  double lateral = 0.0;

  /// Every problem of the generator's own fields (non-finite, out of range), field named;
  /// empty if there is none. Does not check the generated steps: validate() does.
  std::vector<FootstepProblem> validate() const;
  /// The first swing foot, by the rule above.
  Side firstSwingFoot() const noexcept;
  /// Footsteps from `stance` (steps + 1 of them, or none); throws std::invalid_argument listing
  /// every problem of validate() if it has any.
  std::vector<Footstep> generate(const Stance& stance) const;
};

}  // namespace ow::walking
