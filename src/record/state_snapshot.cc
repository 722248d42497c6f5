#include <algorithm>
#include <array>
#include <utility>

#include "record/key_frames.h"

namespace fb {
namespace {

// The arrays of a snapshot, in buffer order, as (pointer into d, length); no allocation, as
// Save runs once a tick.
template <class D>
auto Fields(D* d, int nq, int nv, int na, int nu, int nmocap, int nbody) {
  using P = decltype(d->qpos);
  return std::array<std::pair<P, int>, 9>{{{d->qpos, nq},
                                           {d->qvel, nv},
                                           {d->act, na},
                                           {d->ctrl, nu},
                                           {d->qfrc_applied, nv},
                                           {d->xfrc_applied, 6 * nbody},
                                           {d->mocap_pos, 3 * nmocap},
                                           {d->mocap_quat, 4 * nmocap},
                                           {d->qacc_warmstart, nv}}};
}

}  // namespace

StateSnapshot::StateSnapshot(const mjModel* m)
    : nq_(m->nq), nv_(m->nv), na_(m->na), nu_(m->nu), nmocap_(m->nmocap), nbody_(m->nbody) {
  buf_.assign(1 + nq_ + 3 * nv_ + na_ + nu_ + 6 * nbody_ + 7 * nmocap_, 0.0);
}

void StateSnapshot::Save(const mjData* d) {
  mjtNum* out = buf_.data();
  *out++ = d->time;
  for (const auto& [p, n] : Fields(d, nq_, nv_, na_, nu_, nmocap_, nbody_))
    out = std::copy_n(p, n, out);
  saved_ = true;
}

bool StateSnapshot::Restore(mjData* d) const {
  if (!saved_) return false;
  const mjtNum* in = buf_.data();
  d->time = *in++;
  for (const auto& [p, n] : Fields(d, nq_, nv_, na_, nu_, nmocap_, nbody_)) {
    std::copy_n(in, n, p);
    in += n;
  }
  return true;
}

}  // namespace fb
