// owcomm-render-demo: simulates a push on the humanoid with plain MuJoCo (a joint PD holds the
// "stand" pose, no balance controller), records qpos and overlay data at the physics rate, and
// renders it to an H.264 MP4 with ow::renders. It proves and times the rendering path before
// the harness is wired to it; its "estimated DCM" is the true DCM plus a seeded random walk
// with the matching covariance, a stand-in for the CoMM estimate.
//
//   owcomm-render-demo [--model FILE] [--out video.mp4] [--duration 10] [--fps 30]
//                      [--width 1280] [--height 720] [--msaa 0] [--push 150]
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ow/renders/render_error.hpp"
#include "ow/renders/video.hpp"

namespace {

using ow::renders::Vec2;
using ow::renders::Vec3;

struct Options {
  std::string model = OWCOMM_HUMANOID_MJCF;
  std::string out = "video.mp4";
  double duration = 10.0;  // s
  double fps = 30.0;
  int width = 1280;
  int height = 720;
  int msaa = 0;
  double push = 150.0;  // N, sideways (+y) on the torso for 0.1 s from t = 1 s
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "owcomm-render-demo: %s needs a value\n", a.c_str());
      std::exit(2);
    }
    const char* v = argv[++i];
    if (a == "--model")
      o.model = v;
    else if (a == "--out")
      o.out = v;
    else if (a == "--duration")
      o.duration = std::atof(v);
    else if (a == "--fps")
      o.fps = std::atof(v);
    else if (a == "--width")
      o.width = std::atoi(v);
    else if (a == "--height")
      o.height = std::atoi(v);
    else if (a == "--msaa")
      o.msaa = std::atoi(v);
    else if (a == "--push")
      o.push = std::atof(v);
    else {
      std::fprintf(stderr, "owcomm-render-demo: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  return o;
}

// 2-D convex hull (Andrew's monotone chain), counter-clockwise
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  if (p.size() < 3) return p;
  std::sort(p.begin(), p.end());
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// The model at its "stand" keyframe, the pose the joint PD holds and the body that is pushed.
struct Demo {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<double> q_key;  ///< qpos of the "stand" keyframe
  int torso = 1;
};

/// Loads the model and puts it in its "stand" keyframe (the first one if none is named so);
/// false, having said why, if MuJoCo cannot load it.
bool loadDemo(const Options& opt, Demo& demo) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(opt.model.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) {
    std::fprintf(stderr, "owcomm-render-demo: %s: %s\n", opt.model.c_str(), error);
    return false;
  }
  mjData* d = mj_makeData(m);
  const int key = std::max(mj_name2id(m, mjOBJ_KEY, "stand"), 0);
  mj_resetDataKeyframe(m, d, key);
  mj_forward(m, d);
  demo.m = m;
  demo.d = d;
  demo.q_key.assign(m->key_qpos + key * m->nq, m->key_qpos + (key + 1) * m->nq);
  demo.torso = std::max(mj_name2id(m, mjOBJ_BODY, "torso"), 1);
  return true;
}

constexpr double kGravity = 9.81;
constexpr double kPushStart = 1.0;     // s
constexpr double kPushDuration = 0.1;  // s
constexpr double kSigma = 0.004;       // stand-in estimate error per axis (m)

/// What the overlay carries from step to step: the CoM before (for its velocity) and the
/// stand-in estimate's random walk.
struct OverlayState {
  explicit OverlayState(const mjData* d)
      : omega(std::sqrt(kGravity / d->subtree_com[2])),
        com_prev{d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]} {}

  double omega;  // LIPM natural frequency at the initial height
  std::mt19937 rng{7};
  std::normal_distribution<double> noise{0.0, 1.0};
  Vec2 est_offset{0.0, 0.0};
  Vec3 com_prev;
};

/// Sets the push (sideways on the torso during the push window) and the joint PD holding the
/// keyframe (legs stiff, arms soft); true while the push acts.
bool pushAndHold(const Demo& demo, const Options& opt) {
  const mjModel* m = demo.m;
  mjData* d = demo.d;
  const bool pushing = d->time >= kPushStart && d->time < kPushStart + kPushDuration;
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  if (pushing) d->xfrc_applied[6 * demo.torso + 1] = opt.push;
  for (int a = 0; a < m->nu; ++a) {
    const int j = m->actuator_trnid[2 * a];
    const int qa = m->jnt_qposadr[j];
    const int va = m->jnt_dofadr[j];
    const bool arm = a >= 13;
    d->ctrl[a] =
        (arm ? 100.0 : 3000.0) * (demo.q_key[qa] - d->qpos[qa]) - (arm ? 2.0 : 50.0) * d->qvel[va];
  }
  return pushing;
}

/// The CoM, the true DCM and capture point (CoM velocity by differences), and the stand-in
/// estimate: a bounded random walk around the truth, its covariance sigma² I.
void dcmOverlay(const Demo& demo, int step, OverlayState& s, ow::renders::FrameOverlay& o) {
  const mjData* d = demo.d;
  const Vec3 c{d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]};
  const double dt = demo.m->opt.timestep;
  const Vec3 v = step == 0 ? Vec3{0, 0, 0}
                           : Vec3{(c[0] - s.com_prev[0]) / dt, (c[1] - s.com_prev[1]) / dt,
                                  (c[2] - s.com_prev[2]) / dt};
  s.com_prev = c;
  const double b = std::sqrt(std::max(c[2], 1e-3) / kGravity);  // DCM time constant
  o.com_W = c;
  o.dcm_true_W = Vec3{c[0] + b * v[0], c[1] + b * v[1], c[2] + b * v[2]};
  o.capture_point_W = Vec3{c[0] + v[0] / s.omega, c[1] + v[1] / s.omega, 0.0};
  for (double& e : s.est_offset) e = 0.995 * e + 0.1 * kSigma * s.noise(s.rng);
  o.dcm_est_W = Vec3{(*o.dcm_true_W)[0] + s.est_offset[0], (*o.dcm_true_W)[1] + s.est_offset[1],
                     (*o.dcm_true_W)[2]};
  o.dcm_est_cov_xy = std::array<double, 4>{kSigma * kSigma, 0.0, 0.0, kSigma * kSigma};
  o.dcm_error = std::hypot(s.est_offset[0], s.est_offset[1]);
}

/// CoP and support polygon from the floor contacts.
void contactOverlay(const Demo& demo, ow::renders::FrameOverlay& o) {
  const mjData* d = demo.d;
  double fz_sum = 0.0;
  Vec3 cop{0, 0, 0};
  std::vector<Vec2> points;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    mjtNum f[6];
    mj_contactForce(demo.m, d, i, f);
    if (f[0] <= 0.0) continue;
    for (int k = 0; k < 3; ++k) cop[k] += f[0] * con.pos[k];
    fz_sum += f[0];
    points.push_back({con.pos[0], con.pos[1]});
  }
  if (fz_sum > 0.0) o.cop_W = Vec3{cop[0] / fz_sum, cop[1] / fz_sum, 0.0};
  o.support_polygon_W = convexHull(points);
}

/// Simulates the pushed stand and records qpos and the overlay at the physics rate.
ow::renders::Trajectory simulate(const Demo& demo, const Options& opt) {
  mjData* d = demo.d;
  OverlayState state(d);
  ow::renders::Trajectory traj;
  const int steps = static_cast<int>(std::lround(opt.duration / demo.m->opt.timestep));
  for (int step = 0; step <= steps; ++step) {
    // push and joint PD, then record the state this step starts from
    const bool pushing = pushAndHold(demo, opt);
    mj_forward(demo.m, d);
    ow::renders::FrameOverlay o;
    o.time = d->time;
    dcmOverlay(demo, step, state, o);
    contactOverlay(demo, o);
    o.push.active = pushing;
    o.push.point_W = {d->xipos[3 * demo.torso], d->xipos[3 * demo.torso + 1],
                      d->xipos[3 * demo.torso + 2]};
    o.push.force_W = {0.0, opt.push, 0.0};
    traj.time.push_back(d->time);
    traj.qpos.emplace_back(d->qpos, d->qpos + demo.m->nq);
    traj.overlay.push_back(std::move(o));
    if (step < steps) mj_step(demo.m, d);
  }
  return traj;
}

/// Renders and encodes the trajectory to opt.out and prints what it took; false, having said
/// why, if that fails.
bool render(const mjModel* m, const ow::renders::Trajectory& traj, const Options& opt,
            double physics_seconds) {
  ow::renders::RenderSettings settings;
  settings.width = opt.width;
  settings.height = opt.height;
  settings.fps = opt.fps;
  settings.msaa_samples = opt.msaa;
  try {
    const ow::renders::RenderStats s = ow::renders::renderTrajectory(m, traj, settings, opt.out);
    std::printf(
        "owcomm-render-demo: %s: %d frames (%.3g s at %g fps, %dx%d, msaa %d) in %.1f s "
        "wall (%.1f fps; render+readback %.1f s; physics %.1f s before)\n",
        opt.out.c_str(), s.frames, opt.duration, opt.fps, opt.width, opt.height, opt.msaa,
        s.total_seconds, s.fps(), s.render_seconds, physics_seconds);
  } catch (const ow::renders::RenderError& e) {
    std::fprintf(stderr, "owcomm-render-demo: %s\n", e.what());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  // the model, at its "stand" keyframe
  Demo demo;
  if (!loadDemo(opt, demo)) return 1;
  // simulate and record at the physics rate
  const auto t_start = std::chrono::steady_clock::now();
  const ow::renders::Trajectory traj = simulate(demo, opt);
  const double physics_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  // render and encode
  const bool rendered = render(demo.m, traj, opt, physics_seconds);
  mj_deleteData(demo.d);
  mj_deleteModel(demo.m);
  return rendered ? 0 : 1;
}
