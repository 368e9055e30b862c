// The baseline both the benchmark (BM_MujocoStep) and owcomm-profile-step time: the humanoid held
// at its keyframe by a joint PD on MuJoCo's motors (the harness's default gains: legs 3000/50,
// arms 100/2 — actuators 13 on are the arms), then one bare mj_step.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace ow::bench {

inline void bareMujocoStep(const mjModel* m, mjData* d, const std::vector<double>& q_key) {
  for (int a = 0; a < m->nu; ++a) {
    const int j = m->actuator_trnid[2 * a];
    const int qa = m->jnt_qposadr[j], va = m->jnt_dofadr[j];
    const bool arm = a >= 13;
    d->ctrl[a] =
        (arm ? 100.0 : 3000.0) * (q_key[qa] - d->qpos[qa]) - (arm ? 2.0 : 50.0) * d->qvel[va];
  }
  mj_step(m, d);
}

/// The humanoid of the bare loop: model and data loaded from `mjcf`, held at its "stand" keyframe
/// by bareMujocoStep(); reset() puts it back there. Owns both; error() is MuJoCo's message if the
/// load failed (then ok() is false and nothing else may be called).
class BareMujoco {
 public:
  explicit BareMujoco(const char* mjcf) {
    char error[512] = "";
    m_ = mj_loadXML(mjcf, nullptr, error, sizeof(error));
    if (m_ == nullptr) {
      error_ = error;
      return;
    }
    d_ = mj_makeData(m_);
    key_ = mj_name2id(m_, mjOBJ_KEY, "stand");
    q_key_.assign(m_->key_qpos + key_ * m_->nq, m_->key_qpos + (key_ + 1) * m_->nq);
    reset();
  }
  ~BareMujoco() {
    if (d_ != nullptr) mj_deleteData(d_);
    if (m_ != nullptr) mj_deleteModel(m_);
  }
  BareMujoco(const BareMujoco&) = delete;
  BareMujoco& operator=(const BareMujoco&) = delete;

  bool ok() const { return m_ != nullptr; }
  const std::string& error() const { return error_; }
  void reset() {
    mj_resetDataKeyframe(m_, d_, key_);
    mj_forward(m_, d_);
  }
  void step() { bareMujocoStep(m_, d_, q_key_); }
  const mjModel* model() const { return m_; }
  mjData* data() { return d_; }
  const std::vector<double>& keyQpos() const { return q_key_; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int key_ = -1;
  std::vector<double> q_key_;
  std::string error_;
};

}  // namespace ow::bench
