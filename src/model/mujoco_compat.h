// what differs between the two mujoco versions the project builds against: debian 12's 2.2.2
// (the default) and 3.x (HBAL_MUJOCO_ROOT; tested with 3.5.0, docs/reference.md#mujoco-3).
// every version test of the sources is here, on mjVERSION_HEADER (222; 3005000 for 3.5.0).
#ifndef HBAL_MODEL_MUJOCO_COMPAT_H_
#define HBAL_MODEL_MUJOCO_COMPAT_H_

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <mujoco/mujoco.h>

#if mjVERSION_HEADER >= 300
#define HBAL_MUJOCO3 1
#else
#define HBAL_MUJOCO3 0
#endif

namespace hbal {
namespace mjcompat {

// whether the build's mujoco is 3.x
constexpr bool kMujoco3 = HBAL_MUJOCO3 != 0;

// the longest file name mujoco's virtual file system holds (2.2: 1000 characters, 3.x: any)
constexpr std::size_t kMaxVfsName =
#if HBAL_MUJOCO3
    std::numeric_limits<std::size_t>::max();
#else
    mjMAXVFSNAME;
#endif

// text added to vfs under name; false where mujoco would not take it
inline bool AddVfsBuffer(mjVFS* vfs, const char* name, const void* data, int size) {
#if HBAL_MUJOCO3
  return mj_addBufferVFS(vfs, name, data, size) == 0;
#else
  if (mj_makeEmptyFileVFS(vfs, name, size) != 0) return false;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name)], data, size);
  return true;
#endif
}

// whether equality constraint i is active in the model (3.x: its initial state, eq_active0)
inline bool EqualityActive(const mjModel* m, int i) {
#if HBAL_MUJOCO3
  return m->eq_active0[i] != 0;
#else
  return m->eq_active[i] != 0;
#endif
}

// whether light i is directional
inline bool LightDirectional(const mjModel* m, int i) {
#if HBAL_MUJOCO3
  return m->light_type[i] == mjLIGHT_DIRECTIONAL;
#else
  return m->light_directional[i] != 0;
#endif
}

// a connector geom (arrow, capsule, ...) from a to b
inline void MakeConnector(mjvGeom* g, int type, mjtNum width, const mjtNum a[3],
                          const mjtNum b[3]) {
#if HBAL_MUJOCO3
  mjv_connector(g, type, width, a, b);
#else
  mjv_makeConnector(g, type, width, a[0], a[1], a[2], b[0], b[1], b[2]);
#endif
}

// res = mat vec, mat 3 x 3 row-major (a rotation)
inline void MulMatVec3(mjtNum res[3], const mjtNum mat[9], const mjtNum vec[3]) {
#if HBAL_MUJOCO3
  mju_mulMatVec3(res, mat, vec);
#else
  mju_rotVecMat(res, vec, mat);
#endif
}

// mjData's stack, given back when the frame ends
class StackFrame {
 public:
  explicit StackFrame(mjData* d) : d_(d) {
#if HBAL_MUJOCO3
    mj_markStack(d_);
#else
    mark_ = d_->pstack;
#endif
  }
  ~StackFrame() {
#if HBAL_MUJOCO3
    mj_freeStack(d_);
#else
    d_->pstack = mark_;
#endif
  }
  StackFrame(const StackFrame&) = delete;
  StackFrame& operator=(const StackFrame&) = delete;

  mjtNum* Allocate(int count) {
#if HBAL_MUJOCO3
    return mj_stackAllocNum(d_, count);
#else
    return mj_stackAlloc(d_, count);
#endif
  }

 private:
  mjData* d_;
#if !HBAL_MUJOCO3
  int mark_ = 0;
#endif
};

// bytes of an mjData's stack (2.2: nstack mjtNums; 3.x: its arena, narena bytes)
inline std::size_t StackBytes(const mjModel* m) {
#if HBAL_MUJOCO3
  return static_cast<std::size_t>(m->narena);
#else
  return static_cast<std::size_t>(m->nstack) * sizeof(mjtNum);
#endif
}

// an mjData's stack block (2.2: stack; 3.x: its arena, whose top the stack is)
inline void* StackBlock(mjData* d) {
#if HBAL_MUJOCO3
  return d->arena;
#else
  return d->stack;
#endif
}

// the position stage's joint-space inertia into d->qM, mj_fullM's layout in both (3.x: mj_crb
// fills the compressed-row d->M, mj_makeM scatters it to qM)
inline void ComputeInertia(const mjModel* m, mjData* d) {
#if HBAL_MUJOCO3
  mj_makeM(m, d);
#else
  mj_crb(m, d);
#endif
}

// mj_factorM's factor M = Lᵀ D L, row r: D_r, and L(r, a) for r's ancestors a
// (2.2: qLD at dof_Madr[r], D_r then L(r, a) nearest ancestor first; 3.x: qLD in compressed
// rows, M_rowadr/M_rownnz/M_colind, L(r, a) farthest first and D_r last)
inline double FactorDiagonal(const mjModel* m, const mjData* d, int r) {
#if HBAL_MUJOCO3
  return d->qLD[m->M_rowadr[r] + m->M_rownnz[r] - 1];
#else
  return d->qLD[m->dof_Madr[r]];
#endif
}

// D_r^-1/2
inline double FactorDiagonalSqrtInv(const mjModel* m, const mjData* d, int r) {
#if HBAL_MUJOCO3
  (void)m;
  return std::sqrt(d->qLDiagInv[r]);
#else
  (void)m;
  return d->qLDiagSqrtInv[r];
#endif
}

// f(a, L(r, a)) for each of r's ancestors a (2.2: nearest first; 3.x: farthest first, and
// only where mujoco keeps the row: none for a simple dof, whose entries are zero)
template <typename F>
inline void ForEachFactorEntry(const mjModel* m, const mjData* d, int r, F&& f) {
#if HBAL_MUJOCO3
  const int start = m->M_rowadr[r], end = start + m->M_rownnz[r] - 1;
  for (int k = start; k < end; ++k) f(m->M_colind[k], d->qLD[k]);
#else
  const mjtNum* l = d->qLD + m->dof_Madr[r] + 1;
  for (int a = m->dof_parentid[r]; a >= 0; a = m->dof_parentid[a]) f(a, *l++);
#endif
}

// mujoco 3's J̇ of a point on body (3 x nv each, row-major; the velocity stage done); false
// under 2.2, which has no mj_jacDot (the project's J̇_C θ̇ is its own, constrained_dynamics.cc)
inline bool JacobianDot(const mjModel* m, const mjData* d, mjtNum* jacp, mjtNum* jacr,
                        const mjtNum point[3], int body) {
#if HBAL_MUJOCO3
  mj_jacDot(m, d, jacp, jacr, point, body);
  return true;
#else
  (void)m, (void)d, (void)jacp, (void)jacr, (void)point, (void)body;
  return false;
#endif
}

// the actuator moments dense, nu x nv row-major (eq. (5)'s Sᵀ in column-major): 2.2 keeps
// them so in d; 3.x keeps them in compressed rows, made dense into *scratch
inline const mjtNum* DenseActuatorMoment(const mjModel* m, const mjData* d,
                                         std::vector<mjtNum>* scratch) {
#if HBAL_MUJOCO3
  scratch->resize(static_cast<std::size_t>(m->nu) * m->nv);  // mju_sparse2dense clears it
  if (m->nu > 0) {
    mju_sparse2dense(scratch->data(), d->actuator_moment, m->nu, m->nv, d->moment_rownnz,
                     d->moment_rowadr, d->moment_colind);
  }
  return scratch->data();
#else
  (void)m;
  (void)scratch;
  return d->actuator_moment;
#endif
}

}  // namespace mjcompat
}  // namespace hbal

#endif  // HBAL_MODEL_MUJOCO_COMPAT_H_
