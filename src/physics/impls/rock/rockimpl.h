/* Private: what the rock module shares with the contact module (and the monitors). */
#ifndef RIFT_ROCKIMPL_H
#define RIFT_ROCKIMPL_H
#include <rift/private/riftimpl.h>
#include <vector>
#include <utility>

/* damage codes stored in the "damage" state component, entry 0 */
#define RIFT_ROCK_INTACT  0
#define RIFT_ROCK_TENSILE 1
#define RIFT_ROCK_SHEAR   2
#define RIFT_ROCK_DEBRIS  3 /* discontinuous from the start (RiftSetBody(rift, RIFT_BODY_DEBRIS, g)) */

/* kernel gradient correction (Randles & Libersky 1996; Bonet & Lok 1999): none, of the velocity
   gradient only, or also of the stress divergence (sum_b m_b (S_a B_a + S_b B_b) grad W_ab, with B
   from the previous step, kept in the state) */
typedef enum { RIFT_ROCK_CORRECTION_NONE, RIFT_ROCK_CORRECTION_VELOCITY, RIFT_ROCK_CORRECTION_FULL } RiftRockCorrection;
/* the density rate: the kernel sum (drho/dt = sum_b m_b v_ab . grad W_ab) or -rho tr L with the corrected L
   (-rift_rock_continuity, a trial; docs/bending.md, Stability) */
typedef enum { RIFT_ROCK_CONTINUITY_KERNEL, RIFT_ROCK_CONTINUITY_CORRECTED } RiftRockContinuity;
/* per-particle row of the packed prepare array: S B (D x D), R (NS) */
#define RIFT_ROCK_SR(D) ((D) * (D) + (D) * ((D) + 1) / 2)
#define RIFT_ROCK_SRW(D) ((D) == 2 ? 8 : 16) /* the row's stride: one or two cache lines */

/* a clamp face (RiftRockAddClampFace): the plane x[axis] = x0 where fixed rock of a motion group meets free rock */
typedef struct {
  PetscInt  group, axis;
  PetscReal x0;
} RiftRockClampFace;

typedef struct {
  RiftRockMaterial mat;
  PetscInt         userset;                     /* settings a program made before the scene (RiftSettingFromScene_Private) */
  PetscErrorCode (*sigma0)(const PetscReal[], PetscReal[], void *); /* RiftRockSetInitialStress() */
  void            *sigma0ctx;
  PetscReal        K, G, c, Rt, sinphi, cosphi; /* bulk and shear moduli; reduced strengths */
  PetscReal        alpha, beta;                 /* artificial viscosity (docs/physics.md §2) */
  PetscReal        as_eps, as_n;                /* artificial stress epsilon and exponent */
  PetscBool        failure;                     /* Mohr-Coulomb / tension cut-off on */
  PetscBool        scalar;                      /* the scalar pair loop instead of the vectorised one (-rift_rock_scalar_loop) */
  PetscBool        as_central;                  /* trial: the artificial stress's pair force along the pair only (-rift_rock_artificial_stress_central; every pair loop) */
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
  RiftRockContinuity continuity;                /* the density rate (-rift_rock_continuity) */
  PetscInt         off_tau;                     /* state offset of the deviatoric stress (integrated) */
  PetscInt         fid_dmg, fid_body;           /* fields [mode, t_fail], [body, motion group] (migrated, ghosted, checkpointed, written) */
  PetscInt         fid_fi;                      /* field failure_index (written only, filled before each output; -1: no output) */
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
  /* visibility (RiftRockBonded): for each owned intact rock particle a (packed index) the broken rock particles in
     its neighbour list, [vstart[a], vstart[a+1]) of vpool; made again at a list build and when a particle broke
     (from the lists and the damage only, so the same on every rank layout and after a restart); nvis: particles
     with a non-empty pool (0: no pair is tested) */
  PetscBool              visibility;  /* -rift_rock_visibility (2D) */
  std::vector<PetscInt>  vstart, vpool;
  PetscInt               nvis, vis_builds, vis_broken;
  PetscInt64             nhidden;     /* pair ends hidden in the last rhs (each hidden pair counts from both owners) */
  std::vector<PetscInt>  vsight, vcand; /* the sight of vsight_of (RiftRockSight), nsight of them; scratch of RiftRockHidden */
  std::vector<PetscReal> vcd2;
  PetscInt               vsight_of, nsight;
  PetscReal              vis_rc, vis_dp; /* the rock's support radius, the spacing */
  std::vector<PetscReal> vmask, vones; /* the vectorised loops' bond mask of one particle (1: bonded), and all ones */
  /* a kernel broken by a crack stays broken (docs/physics.md §2: the bond is lost, it does not heal): every pair found
     hidden once is kept in the pair store "rock_hidden" (owner, partner's global id; migrated and checkpointed with
     the owner, both owners of a pair keep it at the same step), so that the bond does not form again when the broken
     particles between move away (two faces pushed together by a crack's debris met at 0.46 dp and bonded there) */
  PetscBool              vis_keep;     /* -rift_rock_visibility_keep */
  PetscInt               ps_hid;       /* the store (-1: none, no visibility or not kept) */
  const RiftPairStore   *hid;          /* rift->st->pairs[ps_hid], or NULL; its vectors are read afresh at every use */
  const PetscInt        *vperm;        /* packed to local index, and the global ids, of the last prepare */
  const PetscInt64      *vgid;
  std::vector<std::pair<PetscInt, PetscInt64>> hidnew; /* pairs hidden at the last rhs and not kept yet: (owner local, partner gid) */
  PetscInt               hid_stamp;    /* nbuildcalls of that rhs: hidnew is kept only in the same layout */
  PetscInt64             nkept;        /* entries of the store after the last step (this rank) */
  PetscBool              Bfresh, Afresh; /* Bnew, Anew hold the last rhs's values */
  PetscReal              react[RIFT_MAX_GROUPS][RIFT_MAX_DIM]; /* local reaction of the last rhs */
  /* mirror clamps (clamp.cxx; docs/bending.md, The mirror clamp) */
  std::vector<RiftRockClampFace> faces;    /* declared by the scene */
  PetscBool              mirror;           /* -rift_rock_clamp_mirror */
  PetscInt               fid_mirror;       /* field "mirror": a clamp particle's partner gid, -2 a source, -1 neither (-1: off) */
  std::vector<PetscInt64> fcount;          /* per face (all ranks): clamp particles with an image, without one, held, moving */
  std::vector<PetscReal> mneed;            /* the sources' gids, sorted, the same on every rank */
  std::vector<PetscInt>  mk, mj;           /* the mirrored packed particles of the lists of build m_builds, and their partners' index in mneed */
  PetscInt               m_builds;
  PetscInt64             nmirror_ghost;    /* ghosts among mk (this rank) */
  std::vector<PetscReal> msrc;             /* the sources' (gid, v) of the last rhs, from every rank */
  std::vector<PetscReal> msave_v;          /* the prescribed velocities of mk, while the rhs has them mirrored */
} Rock;

PETSC_INTERN PetscErrorCode RockMirrorCompose_Private(RiftPhysics);
PETSC_INTERN PetscErrorCode RockMirrorSetUp_Private(Rift, Rock *);
PETSC_INTERN PetscErrorCode RockMirrorInitialize_Private(Rift, Rock *);
PETSC_INTERN PetscErrorCode RockMirrorApply_Private(Rift, Rock *);
PETSC_INTERN PetscErrorCode RockMirrorRestore_Private(Rift, Rock *);
PETSC_INTERN PetscErrorCode RockMirrorView_Private(Rift, Rock *, PetscViewer);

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

/* Is the kernel bond of the intact pair (x_a, x_b) hidden by broken rock between them (visibility, 2D; docs/rock.md)?
   The candidates are the broken rock particles k within the support of both, |ak| < rc and |bk| < rc at the current
   positions.  sight[0..n) holds those within the support of a (RiftRockSight, from the broken rock in a's neighbour
   list): the Verlet lists hold every such k, and b's list holds every k near b, so both owners of the pair find the
   same candidates.  Hidden if
     (i)  a candidate lies within dp/2 of the segment ab: any segment across a straight crack row passes that close
          to one of its particles, or
     (ii) the segment kl of two candidates less than 1.75 dp apart (lattice neighbours along a chain, dp or sqrt(2) dp:
          a 45-degree row leaves gaps that (i) misses; not second neighbours at 2 dp) crosses ab.  One end of a
          crossing link lies within half the link of ab, so only those candidates start a link.
   Both segments are put in a fixed order first, as in RiftRockCutBetween, so both owners get the same answer bitwise;
   the answer does not depend on the order of the candidates.  cand, cd2: scratch of n entries. */
static inline bool RiftRockHidden(const PetscReal *hot, PetscInt HS, const PetscInt *sight, PetscInt n, PetscInt *cand, PetscReal *cd2, const PetscReal *xa, const PetscReal *xb, PetscReal rc2, PetscReal dp)
{
  const PetscReal *p = xa, *q = xb;
  if (xa[0] > xb[0] || (xa[0] == xb[0] && xa[1] > xb[1])) p = xb, q = xa;
  const PetscReal ux = q[0] - p[0], uy = q[1] - p[1], iL2 = 1.0 / (ux * ux + uy * uy);
  const PetscReal near2 = 0.25 * dp * dp, link2 = 1.75 * 1.75 * dp * dp, half2 = 0.9 * 0.9 * dp * dp; /* (half the link)^2, with a margin */
  PetscInt        m = 0;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *k = hot + (size_t)sight[i] * HS, bx = k[0] - xb[0], by = k[1] - xb[1];
    if (!(bx * bx + by * by < rc2)) continue; /* |ak| < rc holds for the sight of a */
    const PetscReal wx = k[0] - p[0], wy = k[1] - p[1], t = PetscMin(PetscMax((wx * ux + wy * uy) * iL2, 0.0), 1.0), ex = wx - t * ux, ey = wy - t * uy;
    cd2[m] = ex * ex + ey * ey;
    if (cd2[m] < near2) return true; /* (i) */
    cand[m++] = sight[i];
  }
  for (PetscInt i = 0; i < m; i++) {
    if (!(cd2[i] < half2)) continue;
    for (PetscInt j = 0; j < m; j++) { /* (ii) */
      if (j == i) continue;
      const PetscReal *k = hot + (size_t)cand[i] * HS, *l = hot + (size_t)cand[j] * HS;
      if (k[0] > l[0] || (k[0] == l[0] && k[1] > l[1])) std::swap(k, l);
      const PetscReal lx = l[0] - k[0], ly = l[1] - k[1];
      if (!(lx * lx + ly * ly < link2)) continue;
      const bool sk = ux * (k[1] - p[1]) - uy * (k[0] - p[0]) > 0, sl = ux * (l[1] - p[1]) - uy * (l[0] - p[0]) > 0;
      if (sk == sl) continue; /* k and l on one side of the pair's line */
      const bool sp = lx * (p[1] - k[1]) - ly * (p[0] - k[0]) > 0, sq = lx * (q[1] - k[1]) - ly * (q[0] - k[0]) > 0;
      if (sp != sq) return true;
    }
  }
  return false;
}

/* whether the owned particle a (packed index) has broken rock in its list (its pool) */
static inline bool RiftRockPool(const Rock *r, PetscInt a)
{
  return r->nvis && r->vstart[a + 1] > r->vstart[a];
}

/* whether the owned particle a (packed index) keeps hidden pairs (Rock::hid) */
static inline bool RiftRockKept(const Rock *r, PetscInt a)
{
  if (!r->hid || r->hid->partner.empty()) return false;
  const PetscInt i = r->vperm[a];
  return r->hid->start[i + 1] > r->hid->start[i];
}

/* whether pairs of the owned particle a may be hidden: broken rock in its list, or pairs hidden before */
static inline bool RiftRockSeesBroken(const Rock *r, PetscInt a)
{
  return RiftRockPool(r, a) || RiftRockKept(r, a);
}

/* the sight of the owned particle a: the broken rock of its pool within the support at the current positions, kept
   for the next pairs of a (Prepare forgets it: the positions change with every right-hand side) */
static inline void RiftRockSight(Rock *r, const PetscReal *hot, PetscInt HS, PetscInt a)
{
  if (r->vsight_of == a) return;
  r->vsight_of = a, r->nsight = 0;
  if (!RiftRockPool(r, a)) return;
  const PetscReal *xa = hot + (size_t)a * HS, rc2 = r->vis_rc * r->vis_rc;
  for (PetscInt i = r->vstart[a]; i < r->vstart[a + 1]; i++) {
    const PetscReal *k = hot + (size_t)r->vpool[i] * HS, dx = k[0] - xa[0], dy = k[1] - xa[1];
    if (dx * dx + dy * dy < rc2) r->vsight[r->nsight++] = r->vpool[i];
  }
}

/* why two rock particles are bonded or not (RiftRockBond) */
typedef enum { RIFT_ROCK_BONDED, RIFT_ROCK_UNBONDED, RIFT_ROCK_CUT, RIFT_ROCK_KEPT, RIFT_ROCK_HIDDEN } RiftRockBondState;

/* psi_ab, the one kernel-bond predicate (docs/physics.md §2) of two rock particles a, b (packed indices; a owned) within
   the support: both intact, of one body, not across a pre-cut, not hidden before (Rock::hid) and not hidden now by
   broken rock between them (RiftRockHidden).  Every loop over bonded pairs asks it: the rock's pair loops (and with
   them the kernel correction M), the sleeping rock's surface test, contact's "not bonded".  The loops may skip it
   where its answer is known: bkey[a] != bkey[b] (not bonded), or no pre-cut and !RiftRockSeesBroken(r, a) (bonded
   iff equal keys).  The rock's pair loops hand RIFT_ROCK_HIDDEN pairs on to be kept (Rock::hidnew). */
template <int D>
static inline RiftRockBondState RiftRockBond(Rock *r, const PetscReal *hot, const PetscReal *cuts, PetscInt a, PetscInt b)
{
  const PetscInt  *bkey = r->bkey.data(), HS = RIFT_HOT(D);
  const PetscReal *xa = hot + (size_t)a * HS, *xb = hot + (size_t)b * HS;
  if (bkey[a] < 0 || bkey[a] != bkey[b]) return RIFT_ROCK_UNBONDED;
  if (r->ncut && RiftRockCutBetween(cuts, r->ncut, xa, xb)) return RIFT_ROCK_CUT;
  if (RiftRockKept(r, a) && r->hid->Find(r->vperm[a], r->vgid[r->vperm[b]]) >= 0) return RIFT_ROCK_KEPT;
  if (RiftRockPool(r, a)) {
    RiftRockSight(r, hot, HS, a);
    if (r->nsight && RiftRockHidden(hot, HS, r->vsight.data(), r->nsight, r->vcand.data(), r->vcd2.data(), xa, xb, r->vis_rc * r->vis_rc, r->vis_dp)) return RIFT_ROCK_HIDDEN;
  }
  return RIFT_ROCK_BONDED;
}

template <int D>
static inline bool RiftRockBonded(Rock *r, const PetscReal *hot, const PetscReal *cuts, PetscInt a, PetscInt b)
{
  return RiftRockBond<D>(r, hot, cuts, a, b) == RIFT_ROCK_BONDED;
}

PETSC_INTERN PetscErrorCode RiftRockGetData_Private(Rift, Rock **);
PETSC_INTERN PetscErrorCode RiftContactGetEnergy_Private(Rift, PetscReal *);
#endif
