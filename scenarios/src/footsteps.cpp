// Footstep lists: validation and the regular-walk generator; equation numbers (W1 …) refer to
// docs/walking.md.
#include "ow/scenarios/footsteps.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace ow::walking {

namespace {

// a value for a message: 4 significant digits
std::string num(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.4g", value);
  return buffer.data();
}

Eigen::Matrix2d rotation(double yaw) {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

// the four corners of a sole rectangle in W (m)
std::array<Eigen::Vector2d, 4> soleCorners(const FootPose& pose, const FootstepLimits& limits) {
  const Eigen::Matrix2d r = rotation(pose.yaw);
  const double hx = 0.5 * limits.sole_length;
  const double hy = 0.5 * limits.sole_width;
  return {pose.position + r * Eigen::Vector2d(hx, hy), pose.position + r * Eigen::Vector2d(-hx, hy),
          pose.position + r * Eigen::Vector2d(-hx, -hy),
          pose.position + r * Eigen::Vector2d(hx, -hy)};
}

// true if the corners of `a` and `b` overlap along `axis` (projection intervals intersect)
bool overlapAlong(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b,
                  const Eigen::Vector2d& axis) {
  double a_min = axis.dot(a[0]), a_max = a_min, b_min = axis.dot(b[0]), b_max = b_min;
  for (std::size_t i = 1; i < 4; ++i) {
    a_min = std::min(a_min, axis.dot(a[i]));
    a_max = std::max(a_max, axis.dot(a[i]));
    b_min = std::min(b_min, axis.dot(b[i]));
    b_max = std::max(b_max, axis.dot(b[i]));
  }
  return a_max > b_min && b_max > a_min;
}

// separating-axis test of two sole rectangles: they intersect iff no edge normal separates them
bool solesIntersect(const FootPose& a, const FootPose& b, const FootstepLimits& limits) {
  const auto ca = soleCorners(a, limits);
  const auto cb = soleCorners(b, limits);
  for (const double yaw : {a.yaw, b.yaw}) {
    const Eigen::Matrix2d r = rotation(yaw);
    if (!overlapAlong(ca, cb, r.col(0)) || !overlapAlong(ca, cb, r.col(1))) return false;
  }
  return true;
}

bool finitePose(const FootPose& pose) {
  return pose.position.allFinite() && std::isfinite(pose.yaw);
}

// the geometric checks of `landing` (foot `side`) against the other foot `support`: reach,
// intersecting soles, lateral distance on the landing foot's own side
void checkPlacement(int step, const std::string& field, Side side, const FootPose& landing,
                    const FootPose& support, const FootstepLimits& limits,
                    std::vector<FootstepProblem>& out) {
  const std::string other = sideName(opposite(side));
  const Eigen::Vector2d offset = landing.position - support.position;
  if (step >= 0 && offset.norm() > limits.max_step_length) {
    out.push_back({step, field + ".position",
                   "lands " + num(offset.norm()) + " m from the " + other +
                       " (support) sole centre, expected at most max_step_length = " +
                       num(limits.max_step_length) + " m"});
  }
  if (solesIntersect(landing, support, limits)) {
    out.push_back({step, field + ".position",
                   std::string("the ") + sideName(side) + " sole (" + num(limits.sole_length) +
                       " × " + num(limits.sole_width) + " m) intersects the " + other +
                       " sole, expected them apart"});
  }
  // lateral distance along the support foot's y axis, positive on the landing foot's side
  const double lateral =
      (rotation(support.yaw).transpose() * offset).y() * (side == Side::kLeft ? 1.0 : -1.0);
  if (lateral < limits.min_lateral_distance) {
    out.push_back({step, field + ".position",
                   "lateral distance to the " + other + " foot " + num(lateral) +
                       " m (positive = on the " + sideName(side) +
                       " side), expected at least min_lateral_distance = " +
                       num(limits.min_lateral_distance) + " m"});
  }
}

// the stance: finite poses, left foot beside and apart from the right one
void checkStance(const Stance& stance, const FootstepLimits& limits,
                 std::vector<FootstepProblem>& out) {
  bool finite = true;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    if (!finitePose(stance.foot(side))) {
      out.push_back(
          {-1, std::string("stance.") + sideName(side), "expected a finite position and yaw"});
      finite = false;
    }
  }
  if (finite)
    checkPlacement(-1, "stance.left", Side::kLeft, stance.left, stance.right, limits, out);
}

// one footstep's own values: finite, positive times; true if its pose can be checked further
bool checkValues(int k, const Footstep& step, std::vector<FootstepProblem>& out) {
  const std::string field = "steps[" + std::to_string(k) + "]";
  const bool finite = step.position.allFinite() && std::isfinite(step.yaw);
  if (!step.position.allFinite()) out.push_back({k, field + ".position", "expected finite"});
  if (!std::isfinite(step.yaw)) out.push_back({k, field + ".yaw", "expected finite"});
  const std::array<std::pair<const char*, double>, 2> times{
      {{"step_time", step.step_time}, {"double_support_time", step.double_support_time}}};
  for (const auto& [name, value] : times) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      out.push_back({k, field + "." + name, "is " + num(value) + " s, expected > 0 and finite"});
    }
  }
  return finite;
}

void addField(std::vector<FootstepProblem>& out, bool ok, const char* field,
              const std::string& message) {
  if (!ok) out.push_back({-1, field, message});
}

}  // namespace

const char* sideName(Side side) noexcept {
  return side == Side::kLeft ? "left" : "right";
}

std::vector<FootstepProblem> validate(const Stance& stance, const std::vector<Footstep>& steps,
                                      const FootstepLimits& limits) {
  std::vector<FootstepProblem> out;
  // the stance, then the list length
  checkStance(stance, limits, out);
  if (steps.size() > static_cast<std::size_t>(limits.max_steps)) {
    out.push_back({-1, "steps",
                   "holds " + std::to_string(steps.size()) + " footsteps, expected at most " +
                       std::to_string(limits.max_steps)});
  }
  // each step against its support foot, the latest pose of the other foot
  FootPose left = stance.left;
  FootPose right = stance.right;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const int k = static_cast<int>(i);
    const Footstep& step = steps[i];
    if (!checkValues(k, step, out)) continue;  // a non-finite pose is not placed
    const FootPose landing{step.position, step.yaw};
    const FootPose& support = step.foot == Side::kLeft ? right : left;
    if (finitePose(support)) {
      checkPlacement(k, "steps[" + std::to_string(k) + "]", step.foot, landing, support, limits,
                     out);
    }
    (step.foot == Side::kLeft ? left : right) = landing;
  }
  return out;
}

std::vector<FootstepProblem> WalkGenerator::validate() const {
  std::vector<FootstepProblem> out;
  const auto finite = [](double v) { return std::isfinite(v); };
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  addField(out, steps >= 0 && steps <= 1000, "steps",
           "is " + std::to_string(steps) + ", expected 0 … 1000");
  addField(out, finite(stride), "stride", "is " + num(stride) + " m, expected finite");
  addField(out, positive(width), "width", "is " + num(width) + " m, expected > 0 and finite");
  addField(out, positive(step_time), "step_time",
           "is " + num(step_time) + " s, expected > 0 and finite");
  addField(out, positive(double_support_time), "double_support_time",
           "is " + num(double_support_time) + " s, expected > 0 and finite");
  addField(out, positive(initial_double_support_time), "initial_double_support_time",
           "is " + num(initial_double_support_time) + " s, expected > 0 and finite");
  addField(out, finite(turn), "turn", "is " + num(turn) + " rad, expected finite");
  addField(out, finite(lateral), "lateral", "is " + num(lateral) + " m, expected finite");
  return out;
}

Side WalkGenerator::firstSwingFoot() const noexcept {
  // the side of the turn, else of the sideways motion, else left
  if (turn != 0.0) return turn > 0.0 ? Side::kLeft : Side::kRight;
  if (lateral != 0.0) return lateral > 0.0 ? Side::kLeft : Side::kRight;
  return Side::kLeft;
}

std::vector<Footstep> WalkGenerator::generate(const Stance& stance) const {
  const std::vector<FootstepProblem> problems = validate();
  if (!problems.empty()) {
    std::string message = "ow::walking::WalkGenerator:";
    // append piece by piece (GCC 12 warns falsely on `" " + std::string&&`, -Wrestrict)
    for (const FootstepProblem& p : problems) message.append(" ").append(p.toString()).append(";");
    throw std::invalid_argument(message);
  }
  std::vector<Footstep> out;
  if (steps == 0) return out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  // path frame at the mid-feet point, mean heading of the feet (W2)
  Eigen::Vector2d path = stance.midpoint();
  double heading = std::atan2(std::sin(stance.left.yaw) + std::sin(stance.right.yaw),
                              std::cos(stance.left.yaw) + std::cos(stance.right.yaw));
  Side side = firstSwingFoot();
  // a footstep lands width/2 to its side of the path frame (W3)
  const auto place = [&](Side foot) {
    const double offset = (foot == Side::kLeft ? 0.5 : -0.5) * width;
    const double ds = out.empty() ? initial_double_support_time : double_support_time;
    out.push_back(
        {foot, path + rotation(heading) * Eigen::Vector2d(0.0, offset), heading, step_time, ds});
  };
  // advancing steps: move the path frame in its own axes, then turn it (W3)
  for (int k = 0; k < steps; ++k) {
    path += rotation(heading) * Eigen::Vector2d(stride, lateral);
    heading += turn;
    place(side);
    side = opposite(side);
  }
  // closing step: the other foot beside the last one, same path frame
  place(side);
  return out;
}

}  // namespace ow::walking
