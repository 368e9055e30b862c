// The baseline both the benchmark (BM_MujocoStep) and owcomm-profile-step time: the humanoid held
// at its keyframe by a joint PD on MuJoCo's motors (the harness's default gains: legs 3000/50,
// arms 100/2 — actuators 13 on are the arms), then one bare mj_step.
#pragma once

#include <mujoco/mujoco.h>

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

}  // namespace ow::bench
