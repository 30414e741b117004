// your own mujoco loop, balanced: derive the reduced model at the stand pose, install the
// controller as mjcb_control, push a body, and say whether the robot stood.
//   own_loop MJCF BODY FORCE_N [--no-control]
// a push of FORCE_N newtons from behind (+x) for 0.1 s at 0.5 s, 3 s simulated; exit 0: stood
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <humanoid_balance/humanoid_balance.h>
#include <mujoco/mujoco.h>

namespace hb = humanoid_balance;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: own_loop MJCF BODY FORCE_N [--no-control]\n");
    return 2;
  }
  const bool control = !(argc > 4 && std::strcmp(argv[4], "--no-control") == 0);
  try {
    hb::MjModelPtr m = hb::LoadModel(argv[1]);
    hb::ReducedModel model = hb::Derive(m.get());  // stand pose, the feet found, k = 5
    hb::Controller controller(m.get(), model);
    const int body = mj_name2id(m.get(), mjOBJ_BODY, argv[2]);
    if (body < 0) throw hb::Error(std::string(argv[2]) + ": no such body");
    mjData* d = mj_makeData(m.get());
    mju_copy(d->qpos, model.qpos0.data(), m->nq);
    mj_forward(m.get(), d);
    const double height = d->xpos[3 * 1 + 2];  // the base's
    if (control) hb::InstallControlCallback(&controller);
    bool stood = true;
    while (d->time < 3.0 && stood) {
      const bool pushing = d->time >= 0.5 && d->time < 0.6;
      d->xfrc_applied[6 * body] = pushing ? std::atof(argv[3]) : 0;
      mj_step(m.get(), d);
      stood = d->xpos[3 * 1 + 2] > 0.7 * height;  // fallen: the base below 70 % of its height
    }
    hb::InstallControlCallback(nullptr);
    std::printf("%s at %.3f s: base %.3f m of %.3f m; %d qp failures; callback error: %s\n",
                stood ? "stood" : "fell", d->time, d->xpos[5], height,
                controller.failed_solves(),
                hb::ControlCallbackError().empty() ? "none" : hb::ControlCallbackError().c_str());
    mj_deleteData(d);
    return stood ? 0 : 1;
  } catch (const hb::Error& e) {
    std::fprintf(stderr, "own_loop: error: %s\n", e.what());
    return 1;
  }
}
