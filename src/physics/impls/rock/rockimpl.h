/* Private: what the rock module shares with the contact module (and the monitors). */
#ifndef RIFT_ROCKIMPL_H
#define RIFT_ROCKIMPL_H
#include <riftimpl.h>
#include <vector>

/* damage codes stored in the "damage" state component, entry 0 */
#define RIFT_ROCK_INTACT  0
#define RIFT_ROCK_TENSILE 1
#define RIFT_ROCK_SHEAR   2
#define RIFT_ROCK_DEBRIS  3 /* discontinuous from the start (RiftSetBody(rift, RIFT_BODY_DEBRIS, g)) */

/* kernel gradient correction (Randles & Libersky 1996; Bonet & Lok 1999): none, of the velocity
   gradient only, or also of the stress divergence (sum_b m_b (S_a B_a + S_b B_b) grad W_ab, with B
   from the previous step, kept in the state) */
typedef enum { RIFT_ROCK_CORRECTION_NONE, RIFT_ROCK_CORRECTION_VELOCITY, RIFT_ROCK_CORRECTION_FULL } RiftRockCorrection;
/* per-particle row of the packed prepare array: S B (D x D), R (NS) */
#define RIFT_ROCK_SR(D) ((D) * (D) + (D) * ((D) + 1) / 2)
#define RIFT_ROCK_SRW(D) ((D) == 2 ? 8 : 16) /* the row's stride: one or two cache lines */

typedef struct {
  RiftRockMaterial mat;
  PetscReal        K, G, c, Rt, sinphi, cosphi; /* bulk and shear moduli; reduced strengths */
  PetscReal        alpha, beta;                 /* artificial viscosity (PHYSICS.md §2) */
  PetscReal        as_eps, as_n;                /* artificial stress epsilon and exponent */
  PetscBool        failure;                     /* Mohr-Coulomb / tension cut-off on */
  PetscBool        scalar;                      /* the scalar pair loop instead of the vectorised one (-rift_rock_scalar_loop) */
  PetscBool        generic;                     /* the compiler-vectorised loop instead of the AVX2 one (-rift_rock_generic_simd) */
  PetscBool        prestage_failure;            /* failure as set, kept while the relaxation pre-stage turns it off */
  PetscReal        prestage_damping;            /* damping as set, likewise */
  PetscBool        mixed;                       /* trial: float pair arithmetic in the vectorised loop (-rift_rock_mixed_precision) */
  /* sleeping far-field rock (docs/performance.md): intact rock far from activity and quiet for a while is not integrated */
  PetscBool        sleep;
  PetscReal        sleep_eps, sleep_dist, sleep_vtol; /* speed threshold as a fraction of R_t/(rho0 c); distance to activity (dp) */
  PetscInt         sleep_every, sleep_nquiet, fid_quiet, fid_asleep;
  PetscInt64       nasleep;                      /* sleeping particles after the last decision (all ranks) */
  PetscBool        gravity;                     /* the gravity module runs (reactions subtract m g) */
  PetscReal        damping;                     /* mass-proportional damping c (1/s) of free rock */
  PetscInt         ncut;                        /* pre-cuts (RiftRockAddCut), in rift->st->cuts */
  PetscBool        cutload;                     /* some cut carries a pressure */
  RiftRockCorrection corr;                      /* kernel gradient correction */
  PetscInt         off_tau;                     /* state offset of the deviatoric stress (integrated) */
  PetscInt         fid_dmg, fid_body;           /* fields [mode, t_fail], [body, motion group] (migrated, ghosted, checkpointed, written) */
  PetscInt         ntau;                        /* 4 in 2D (xx, yy, xy, zz), 6 in 3D */
  PetscInt         fid_B;                       /* field of the correction matrix B of the last step (full correction) or -1 */
  std::vector<PetscReal> Bnew;                  /* B of the last rhs, by local index, for PostStep */
  PetscInt         fid_acc;                     /* with water: field of the acceleration of the last step (Adami wall), or -1 */
  std::vector<PetscReal> Anew;                  /* acceleration of the last rhs, by local index, for PostStep */
  /* packed (cell-ordered) per-particle data from prepare, owned + ghosts */
  std::vector<PetscReal> SR;   /* sigma/rho^2 and artificial stress R, NS each (NS = D(D+1)/2) */
  std::vector<PetscInt>  bkey; /* body if intact rock, -1 if broken, -2 if not rock: bonded iff equal and >= 0 */
  std::vector<PetscInt>  grp;  /* motion group (0 free) */
  PetscInt               nbroken; /* broken particles among owned + ghosts at the last prepare (failure never heals) */
  /* bond lists of the vectorised pair loop: for the j-th owned rock particle (nb.owned[ROCK]) its bonded
     neighbours (same body, both intact), padded to a multiple of RIFT_SIMD_W with the phantom particle nall
     (at infinity, no mass: its terms are exactly zero); made again at a list build (a bond that broke since is
     masked in the loop) */
  std::vector<PetscInt>  bstart, bonds;
  PetscInt               bond_builds;
  PetscBool              Bfresh, Afresh; /* Bnew, Anew hold the last rhs's values */
  PetscReal              react[RIFT_MAX_GROUPS][RIFT_MAX_DIM]; /* local reaction of the last rhs */
} Rock;

/* Does the pair (x_a, x_b) cross a pre-cut (2D segments x0 y0 x1 y1 p)?  No kernel bond crosses one.
   The pair is put in a fixed order first, so both owners of a pair get the same answer bitwise. */
static inline bool RiftRockCutBetween(const PetscReal *cuts, PetscInt ncut, const PetscReal *xa, const PetscReal *xb)
{
  const PetscReal *p = xa, *q = xb;
  if (xa[0] > xb[0] || (xa[0] == xb[0] && xa[1] > xb[1])) p = xb, q = xa;
  for (PetscInt k = 0; k < ncut; k++) {
    const PetscReal *c = cuts + 5 * k, ux = c[2] - c[0], uy = c[3] - c[1];
    const bool       sp = ux * (p[1] - c[1]) - uy * (p[0] - c[0]) > 0, sq = ux * (q[1] - c[1]) - uy * (q[0] - c[0]) > 0;
    if (sp == sq) continue; /* both on one side of the cut's line */
    const PetscReal wx = q[0] - p[0], wy = q[1] - p[1];
    const bool      s0 = wx * (c[1] - p[1]) - wy * (c[0] - p[0]) > 0, s1 = wx * (c[3] - p[1]) - wy * (c[2] - p[0]) > 0;
    if (s0 != s1) return true; /* the cut's ends lie on both sides of the pair's line */
  }
  return false;
}

PETSC_INTERN PetscErrorCode RiftRockGetData_Private(Rift, Rock **);
PETSC_INTERN PetscErrorCode RiftContactGetEnergy_Private(Rift, PetscReal *);
#endif
