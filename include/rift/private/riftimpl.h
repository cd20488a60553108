/* Rift private implementation header: the Rift and RiftPhysics objects, the particle store,
   the neighbour lists and the hooks a physics module fills. */
#ifndef RIFTIMPL_H
#define RIFTIMPL_H

#include <rift.h>
#include <rift/private/riftio.h>
#include <petsc/private/petscimpl.h>
#include <petscdmda.h>
#include <vector>
#include <string>
#include <cstdint>
#include <cmath>
#include <new>
#include <utility>
#include <algorithm>

/* lanes of the vectorised pair loops (docs/performance.md): four doubles, one 256-bit register of AVX2 (GCC
   keeps 256-bit vectors on AVX-512 machines too, and four lanes waste the least on padding); two on the
   x86-64 baseline (SSE2).  The lanes keep partial sums that are added in a fixed order. */
#if defined(__AVX__)
  #define RIFT_SIMD_W 4
#else
  #define RIFT_SIMD_W 2
#endif

#define RIFT_MAX_DIM     3
#define RIFT_MAX_PHYSICS 16
#define RIFT_MAX_FIELDS  32
#define RIFT_MAX_PAIRSTORES 4
#define RIFT_MAX_MONITORS 16
#define RIFT_MAX_GHOST_UNIT 16
#define RIFT_MAX_GROUPS  8 /* motion groups of RiftSetBody() */

/* Kernel kinds that get a compiled (inlined) pair loop; anything else goes through function pointers. */
typedef enum { RIFT_KERNEL_CUBIC, RIFT_KERNEL_WENDLAND, RIFT_KERNEL_QUINTIC, RIFT_KERNEL_USER } RiftKernelKind;

typedef struct {
  RiftKernelKind      kind;
  RiftKernelFunctions f;
  char                name[64];
} RiftKernel;

/* ---- physics modules */
typedef struct _RiftPhysicsOps *RiftPhysicsOps;
struct _RiftPhysicsOps {
  PetscErrorCode (*setfromoptions)(RiftPhysics, PetscOptionItems *);
  PetscErrorCode (*setup)(RiftPhysics);      /* declare state components, swarm fields, aux arrays */
  PetscErrorCode (*initialize)(RiftPhysics); /* set initial values after particles are inserted */
  PetscErrorCode (*prepare)(RiftPhysics);    /* per-particle work before the pair loops (EOS, ...) */
  PetscErrorCode (*prepare2)(RiftPhysics);   /* second pass that needs prepare of all modules (wall pressure) */
  PetscErrorCode (*rhs)(RiftPhysics);        /* accumulate rates into the work arrays */
  PetscErrorCode (*poststep)(RiftPhysics);   /* after an accepted step (checks, failure, ...) */
  PetscErrorCode (*stabledt)(RiftPhysics, PetscReal *); /* local limit from the last rhs */
  PetscErrorCode (*prestage)(RiftPhysics, PetscBool on, PetscReal c); /* the relaxation pre-stage (docs/starts.md): on, with damping c (1/s); off */
  PetscErrorCode (*view)(RiftPhysics, PetscViewer);
  PetscErrorCode (*output)(RiftPhysics); /* before an output: fill the module's derived written fields (failure index) */
  PetscErrorCode (*destroy)(RiftPhysics);
};

struct _p_RiftPhysics {
  PETSCHEADER(struct _RiftPhysicsOps);
  Rift          rift;
  void         *data;
  PetscLogEvent event;
  /* the order modules run in is declared: each names the modules that must run before it when present (they add
     to the same rates, so the order fixes the sums; RiftPhysicsSetRunAfter()); ties keep the order of addition */
  char          after[RIFT_MAX_PHYSICS][64];
  PetscInt      nafter;
};

/* ---- scene hooks */
typedef struct {
  PetscErrorCode (*setup)(Rift);              /* the registered function: declares everything, adds particles */
  PetscErrorCode (*view)(Rift, PetscViewer);  /* RiftSceneSetView(): what the scene built, in RiftView() */
  PetscErrorCode (*destroy)(void **);         /* RiftSceneSetContext(): the scene's private data */
  void *data;
} RiftSceneOps;

/* A staged particle (added by the scene before the swarm exists). */
typedef struct {
  PetscInt64 gid;
  PetscInt   phase;
  PetscReal  x[RIFT_MAX_DIM], v[RIFT_MAX_DIM], p0;
  PetscInt   body, group; /* RiftSetBody() */
} RiftStagedParticle;

/* ---- the particle store (docs/particles.md): every per-particle field is registered once, by the core
   or by the module that owns it, with what it is (RiftFieldFlag, rift.h) */
#define RIFT_FIELD_KEPT (RIFT_FIELD_MIGRATED | RIFT_FIELD_CHECKPOINTED) /* per-particle history: travels and restarts */
typedef struct {
  char     name[64];
  PetscInt bs;
  PetscInt flags; /* RiftFieldFlag */
  PetscInt off;   /* integrated: offset in the state block; else -1 (the values live in RiftStore::field[id]) */
  char     comps[160]; /* bs > 1: its components' names, comma-separated, for the output (RiftFieldSetComponents); "" */
} RiftField;

/* Sparse per-pair history (docs/physics.md §3, the contact springs): entries keyed by their owner (an owned particle)
   and the partner's global id, nv reals each, in CSR by owner local index: particle i has the entries
   [start[i], start[i+1]).  Only particles that have entries cost more than one index.  Entries migrate,
   reorder and checkpoint with their owners; they are never ghosted. */
struct RiftPairStore {
  char                    name[64];
  PetscInt                nv;
  std::vector<PetscInt>   start;   /* nlocal + 1 */
  std::vector<PetscInt64> partner; /* per entry */
  std::vector<PetscReal>  val;     /* per entry, nv each */
  PetscInt                Find(PetscInt i, PetscInt64 g) const
  {
    for (PetscInt e = start[i]; e < start[i + 1]; e++)
      if (partner[e] == g) return e;
    return -1;
  }
  PetscInt Size() const { return (PetscInt)partner.size(); }
};

typedef struct {
  PetscErrorCode (*fn)(Rift, PetscInt, PetscReal, void *);
  void *ctx;
  PetscErrorCode (*destroy)(void **);
} RiftMonitor;

/* Neighbour lists, in packed (cell-ordered) indices k: for each packed particle k that is owned,
   the neighbours within support + skin, grouped by phase, each group in a decomposition-
   independent order (cell order, then global id), so every sum over neighbours is bitwise
   reproducible.  Ghost entries have empty groups. */
typedef struct {
  std::vector<PetscInt> off; /* size nall*RIFT_NUM_PHASES + 1: group (k,ph) is [off[k*NP+ph], off[k*NP+ph+1]) */
  std::vector<PetscInt> nbr;
  std::vector<PetscReal> xref; /* positions at the last build, owned then ghosts (dim each): lists,
                                  owners and ghosts all follow from these, so a restart that
                                  restores them rebuilds the very same lists */
  PetscReal             skin;                    /* the default skin, in units of dp (-rift_skin) */
  PetscReal             skinph[RIFT_NUM_PHASES]; /* each phase's skin (docs/performance.md): a pair uses the mean */
  PetscInt              triggered[RIFT_NUM_PHASES]; /* rebuilds each phase's Verlet test asked for (several may at once) */
  PetscInt              nbuilds;
  PetscInt64            npairs_water; /* listed pairs of owned water particles (all phases) */
  /* packed indices of the owned particles of each phase, in packed order, and of the owned rock particles with
     water in their lists ("wet" rock, the only rock the coupling visits) */
  std::vector<PetscInt> owned[RIFT_NUM_PHASES], wet;
  /* cell list scratch; cells are stored along a Morton (Z-order) curve: cellrank[c] is the place of
     linear cell c on it, so that neighbouring cells in every direction lie close in memory */
  std::vector<PetscInt> cellstart, cellof, cellrank;
} RiftNeighbors;

/* a node of the recursive coordinate bisection: ranks [r0, r1) split at x[axis] = cut */
typedef struct {
  PetscInt  r0, r1, axis, left, right;
  PetscReal cut;
} RiftRCBNode;

typedef enum { RIFT_PARTITION_RCB, RIFT_PARTITION_DMDA } RiftPartitionType;
PETSC_INTERN const char *const RiftPartitionTypes[]; /* their names, for -rift_partition (riftregis.cxx) */

/* cache-line aligned storage for the pair-loop copy: one particle per 64-byte line in 2D */
template <class T>
struct RiftAlignedAllocator {
  using value_type = T;
  RiftAlignedAllocator() = default;
  template <class U>
  RiftAlignedAllocator(const RiftAlignedAllocator<U> &)
  {
  }
  T   *allocate(size_t n) { return static_cast<T *>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T *p, size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const RiftAlignedAllocator<U> &) const
  {
    return true;
  }
  template <class U>
  bool operator!=(const RiftAlignedAllocator<U> &) const
  {
    return false;
  }
};

/* C++ containers of a Rift, constructed in RiftCreate (the PETSc header is plain calloc'd memory). */
struct RiftStore {
  std::vector<RiftStagedParticle> staged;
  std::vector<PetscInt64>         gid;   /* owned + ghosts */
  std::vector<PetscInt>           phase; /* owned + ghosts */
  std::vector<PetscReal>          mass;  /* owned + ghosts */
  std::vector<PetscReal>          Yall;  /* state of owned + ghosts when there are ghosts */
  std::vector<PetscReal>          field[RIFT_MAX_FIELDS]; /* non-integrated fields, (owned + ghosts) * bs each, local order */
  std::vector<PetscReal>          gfbuf[2];               /* scratch of the ghost update of the ghosted fields */
  RiftPairStore                   pairs[RIFT_MAX_PAIRSTORES];
  RiftNeighbors                   nb;
  /* pair-loop copy of every particle, in cell order (one cache line per particle in 2D):
     hot[k*RIFT_HOT(dim) + ...] = x[dim], v[dim], rho, P/rho^2, m/rho, m; perm[k] = local index
     (P/rho^2 and the volume m/rho are what the pair terms need: divisions per particle, not per
     pair); hph[k] = phase */
  std::vector<PetscReal, RiftAlignedAllocator<PetscReal>> hot;
  std::vector<PetscInt>  perm, iperm, hph; /* packed -> local, local -> packed, packed phases */
  /* domain decomposition: per rank a box lo[dim], hi[dim] (outer faces at +-inf) */
  std::vector<PetscReal> boxes;
  std::vector<RiftRCBNode> rcb;             /* RCB tree (node 0 is the root) */
  std::vector<PetscInt>  slab[RIFT_MAX_DIM]; /* DMDA partition: first cell of each slab, size p+1 */
  /* ghosts: periodic shift of each ghost (dim each) */
  std::vector<PetscReal> gshift;
  std::vector<PetscReal> gbuf[2]; /* scratch of RiftGhostsUpdatePacked */
  /* KDK rates carried through a migration or a restart before the TS exists */
  std::vector<PetscReal> rates, ratept;
  /* pre-cuts of the rock (RiftRockAddCut): x0, y0, x1, y1, p per cut */
  std::vector<PetscReal> cuts;
  /* global ids removed through open faces, sorted (the same on every rank; the census expects none of them) */
  std::vector<PetscInt64> removed;
  /* the slabs of wall layers RiftAddWallLayers made (docs/boundaries.md): per slab RIFT_SLAB values: face, plane
     (the box face), thickness, the box's lo[3], hi[3], and the mask of its walled faces; water inside one, past the
     inner layer's centres by dp/2 and 1.5 dp short of its outer side, has leaked into it (RiftWallLeakCheck_Private) */
  std::vector<PetscReal> slabs;
};
#define RIFT_HOT(dim)     (2 * (dim) + 4)
#define RIFT_HOT_X        0
#define RIFT_HOT_V(dim)   (dim)
#define RIFT_HOT_RHO(dim) (2 * (dim))
#define RIFT_HOT_P(dim)   (2 * (dim) + 1)
#define RIFT_HOT_VOL(dim) (2 * (dim) + 2)
#define RIFT_HOT_M(dim)   (2 * (dim) + 3)
#define RiftFieldArray(rift, id) ((rift)->st->field[id].data())

struct _RiftOps {
  PetscErrorCode (*dummy)(Rift);
};

struct _p_Rift {
  PETSCHEADER(struct _RiftOps);
  PetscBool setupcalled;

  /* scene */
  char         scenetype[64];
  RiftSceneOps scene;

  /* geometry and discretisation */
  PetscInt  dim;
  PetscReal lo[RIFT_MAX_DIM], hi[RIFT_MAX_DIM];
  PetscReal dp, hfac, h, rc; /* spacing, h/dp, smoothing length (the largest of the phases'), support radius of h */
  PetscReal hph[RIFT_NUM_PHASES], hphfac[RIFT_NUM_PHASES]; /* h of each phase (a pair uses the larger: RiftPairH); the scene's h/dp per phase (0: hfac) */
  PetscReal g[RIFT_MAX_DIM];
  PetscInt  nlayers; /* wall layers needed for a full support */
  RiftKernel kernel;

  PetscReal        memavail;     /* bytes of memory available (rank 0, read once by RiftCheckParticleBudget; 0: not yet, -1: unknown) */
  PetscBool        inscene;      /* the scene's set-up function is running: its module settings are defaults (RiftSettingFromScene_Private) */
  PetscBool        stop;         /* RiftStop() */
  PetscErrorCode (*gfun)(PetscReal, PetscReal[], void *); /* RiftSetGravityFunction() */
  void            *gctx;
  PetscErrorCode (*gdestroy)(void **);
  PetscInt         curbody, curgroup; /* RiftSetBody() */

  /* physics */
  PetscInt    nphys;
  RiftPhysics phys[RIFT_MAX_PHYSICS];

  /* particles */
  DM         swarm, celldm;
  RiftStore *st;
  PetscInt64 nstaged_global; /* next global id */
  PetscInt   nlocal, nghost; /* owned and ghost particles */
  PetscInt64 nglobal;
  PetscInt64 nphase[RIFT_NUM_PHASES];
  PetscBool  mobile[RIFT_NUM_PHASES]; /* integrated phases */
  PetscBool  hasphase[RIFT_NUM_PHASES];
  PetscReal  phase_rho0[RIFT_NUM_PHASES]; /* reference density: particle mass = rho0 dp^dim */
  PetscBool  pairs[RIFT_NUM_PHASES][RIFT_NUM_PHASES]; /* neighbour groups the modules need */

  /* the particle store: registered fields; the integrated ones make the packed TS state, bs values per
     particle: x[dim], v[dim], then the modules' integrated fields */
  PetscInt  bs, xoff, voff, rhooff;
  RiftField field[RIFT_MAX_FIELDS];
  PetscInt  nfield, gfbs; /* fields; reals per particle of the ghosted non-integrated fields */
  PetscInt  npairstore;
  Vec      X;                 /* TS solution, owned particles */
  const PetscReal *Y; /* during rhs: state of owned + ghost particles */
  PetscReal       *F; /* during rhs: rates of owned particles */
  PetscReal        tnow;
  PetscBool        stepping; /* between the pre-step and the post-step of a TS step */
  /* what the fused end-of-step pass of the kick-drift-kick found in the new state (RiftKDKFinalKick_Private):
     the first particle with a non-finite value and outside the domain (-1: none), and for the Verlet test
     max |x - x_build|, max |v| and max (|x - x_build| + 2 dt |v|) with dt the step just taken */
  struct {
    PetscBool valid;
    PetscInt  badfinite, baddomain, nout; /* nout: owned particles beyond an open face (removed at the next rebuild) */
    PetscReal dmax[RIFT_NUM_PHASES], vmax[RIFT_NUM_PHASES], dvmax[RIFT_NUM_PHASES], dt; /* per phase: each has its skin */
  } chk;

  PetscInt aux_pressure; /* field id of the water pressure, or -1 */
  PetscInt fid_asleep;   /* field "asleep" (1: not integrated, its rates are zero; docs/performance.md), or -1 */

  /* statistics of the last rhs, for the time step limits */
  PetscReal maxsignal[RIFT_NUM_PHASES]; /* per phase: max_i (c_i + |v_i|) */
  PetscReal maxacc;                     /* max_i |a_i| */
  PetscReal maxvisc[RIFT_NUM_PHASES];   /* per phase: max kinematic viscosity equivalent (m^2/s) */
  PetscReal cfl, cfl_rock, cforce, cvisc; /* CFL numbers of the water (and walls) and of the rock (docs/physics.md §6; rock <= 0: the water's) */
  PetscReal user_cfl_rock;                /* -rift_cfl_rock (<= 0: none; it beats RiftSetRockCFL of a scene) */
  PetscReal dtstable;
  PetscBool warned_clip;

  /* time stepping */
  TS ts;

  /* output */
  char         outdir[PETSC_MAX_PATH_LEN];
  PetscReal    outinterval, nextout;
  PetscBool    output;
  RiftIOSeries series;

  /* monitors */
  PetscInt    nmon;
  RiftMonitor mon[RIFT_MAX_MONITORS];

  /* parallel: decomposition, migration, ghosts */
  RiftPartitionType parttype;
  PetscReal         balance_threshold; /* rebalance (RCB) when max/mean particles exceeds it */
  PetscBool         periodic[RIFT_MAX_DIM];
  /* open faces (RiftSetFaceOpen, docs/boundaries.md): what leaves through them is removed at the next rebuild */
  PetscBool         open[2 * RIFT_MAX_DIM];
  PetscInt          openset;            /* faces a program set before the scene (the scene's call does not replace them) */
  PetscInt64        nids;               /* ids ever issued: 0..nids-1; nglobal = nids - removed */
  PetscInt64        nremoved[RIFT_NUM_PHASES];
  PetscReal         mremoved[RIFT_NUM_PHASES]; /* summed in global-id order within each removal */
  PetscInt          nremovals;          /* rebuilds that removed particles */
  PetscSF           ghostsf;            /* roots: owned particles; leaves: ghost slots */
  MPI_Datatype      rowtype, ptype, fieldtype; /* bs reals (a state row), dim reals (a position), gfbs reals (the ghosted fields of a particle) */
  MPI_Datatype      unittype[RIFT_MAX_GHOST_UNIT]; /* k+1 reals, for RiftGhostsUpdatePacked */
  PetscBool         decomp_ready;
  PetscInt          nmigrate, nrebalance, nbuildcalls;
  PetscInt64        nmoved;             /* particles sent by migrations, summed over ranks */
  PetscReal         imbalance;          /* of the last decomposition */
  PetscBool         migrate_fields;
  PetscInt64        droptest;           /* testing: a global id the first migration loses */     /* swarm carries xref and KDK rates (more than one rank) */

  /* the relaxation pre-stage (RiftSetRelaxation, docs/starts.md) */
  struct {
    PetscReal time, damping, speed;   /* longest pre-stage (s; 0: none), damping c (1/s), speed below which it ends (m/s) */
    char      file[PETSC_MAX_PATH_LEN]; /* the relaxed state: read if it exists, else written */
    PetscBool on, loaded, done;       /* in the pre-stage now; the relaxed state came from the file; a pre-stage ran */
    PetscBool hold_water;             /* "held": the water does not move and loads nothing in the pre-stage (sudden FSI activation at t0) */
    PetscReal t, vmax, vwater;        /* its length and the largest speeds at its end (solids, water) */
    PetscReal speed_water;            /* the water's bound (a free surface keeps a few mm/s) */
    PetscErrorCode (*hook)(Rift, RiftPreStagePoint, PetscBool *, void *); /* RiftSetPreStageHook(): the scene's part */
    PetscBool failure;                /* -rift_relax_failure: failure stays on in the pre-stage */
    void *hookctx;
    PetscErrorCode (*hookdestroy)(void **);
    PetscInt  steps;
    PetscInt  monitor;                /* -rift_relax_monitor: print the largest speeds every this many steps (0: never) */
  } relax;

  /* checkpoint and restart */
  PetscInt  ckpt_interval, ckpt_last;
  char      ckpt_file[PETSC_MAX_PATH_LEN], restart_file[PETSC_MAX_PATH_LEN];
  PetscBool restarted;
  PetscReal restart_t, restart_dt;
  PetscInt  restart_step;
  PetscBool restart_fsal;
  int       restart_oidx;

  PetscViewer       viewer;     /* -rift_view (NULL: none): RiftView() after set-up and at the end of RiftSolve(); open
                                   for the run (stdout, ascii:file) so both views land in one file */
  PetscViewerFormat viewfmt;
  PetscInt  nswarmfields;
  size_t    swarmbytes;
  char      swarmfieldnames[512];
  /* user overrides read in RiftSetFromOptions (0: scene default) */
  PetscReal user_dp, user_hfac, user_hphfac[RIFT_NUM_PHASES];
  PetscReal default_tmax;
  PetscInt  last_monitor_step;
};

/* Smoothing length of a pair of phases: the larger of the two (exactly h when the phases share it).  Not the
   mean: the water's wall condition (Adami et al.) needs the rock that bounds it to fill the water's whole
   support; with the mean (1.15 dp for water 1.3 and rock 1.0) the cave water was squeezed into its walls
   (pressure six times the hydrostatic within 0.2 s, docs/performance.md) */
static inline PetscReal RiftPairH(const struct _p_Rift *rift, PetscInt a, PetscInt b)
{
  return PetscMax(rift->hph[a], rift->hph[b]);
}

/* default Verlet skins in units of dp: the water's wider, measured on the whole dam break (docs/performance.md) */
#define RIFT_SKIN_DEFAULT       0.3
#define RIFT_SKIN_WATER_DEFAULT 0.8

/* Verlet skin of a pair of phases, in units of dp: the mean of the two, so that the list of a pair stays valid
   while each side keeps within half its own skin (RiftNeighborsCheck tests each phase against its skin), and
   the largest, which sizes the cells, the ghost layer and the stickiness of ownership */
static inline PetscReal RiftPairSkin(const struct _p_Rift *rift, PetscInt a, PetscInt b);
static inline PetscReal RiftMaxSkin(const struct _p_Rift *rift);

/* log events */
PETSC_EXTERN PetscLogEvent RIFT_SetUp, RIFT_Solve, RIFT_RHS, RIFT_Neighbors, RIFT_Ghosts, RIFT_GhostUpdate, RIFT_Migrate, RIFT_Balance, RIFT_Output, RIFT_Monitor, RIFT_Checks, RIFT_Checkpoint;

/* ---- internal API */
PETSC_INTERN PetscErrorCode RiftKernelSetType_Private(Rift, const char[]);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Private(Rift, const char[], RiftPhysics *);
PETSC_INTERN PetscErrorCode RiftPhysicsDestroy_Private(RiftPhysics *);
PETSC_INTERN PetscErrorCode RiftPhysicsSort_Private(Rift);
PETSC_INTERN PetscErrorCode RiftGetPhysicsOf_Private(Rift, RiftPhysicsType, const char caller[], PetscBool sets, RiftPhysics *);
/* A module setting from one of its setters: a program's call (outside the scene) beats the scene's (inside it), so
   that a program may set, say, the rock material before RiftSetUp() and the scene's default does not replace it.
   Returns true when this call is the scene's and the program set the value already (bit of *userset). */
static inline PetscBool RiftSettingFromScene_Private(Rift rift, PetscInt *userset, PetscInt bit)
{
  if (rift->inscene) return (PetscBool)((*userset & bit) != 0);
  *userset |= bit;
  return PETSC_FALSE;
}
PETSC_INTERN PetscErrorCode RiftStateAddComponent(Rift, const char[], PetscInt bs, PetscInt *off);
PETSC_INTERN PetscErrorCode RiftFieldRegister(Rift, const char[], PetscInt bs, PetscInt flags, PetscInt *id);
PETSC_INTERN PetscErrorCode RiftFieldFind(Rift, const char[], PetscInt *id);
PETSC_INTERN PetscErrorCode RiftFieldSetComponents(Rift, PetscInt id, const char names[]);
PETSC_INTERN PetscErrorCode RiftPairStoreRegister(Rift, const char[], PetscInt nv, PetscInt *id);
PETSC_INTERN PetscErrorCode RiftPairStoreUpdate(Rift, PetscInt id, const char keep[], const std::vector<std::pair<PetscInt, PetscInt64>> &fresh);
PETSC_INTERN PetscErrorCode RiftStoreResize(Rift, PetscInt nl, PetscInt nall);
PETSC_INTERN PetscErrorCode RiftStorePermute(Rift, const PetscInt order[]);
/* every rank's records (reals) gathered on every rank, in rank order: the same array on all (decomp.cxx) */
PETSC_INTERN PetscErrorCode RiftAllGatherReals_Private(MPI_Comm, const std::vector<PetscReal> &mine, std::vector<PetscReal> &all);
PETSC_INTERN PetscErrorCode RiftStoreMigratePairs(Rift, const std::vector<PetscMPIInt> &owner, const std::vector<PetscInt64> &oldgid);
PETSC_INTERN PetscErrorCode RiftGhostsUpdateFields(Rift);
PETSC_INTERN size_t         RiftStoreBytes(Rift, size_t *integrated);
PETSC_INTERN PetscErrorCode RiftSleepEnable_Private(Rift, PetscInt *fid);
/* a particle's share of the work, for the load balance: by phase, and a sleeping particle next to nothing */
static inline PetscInt64 RiftParticleWeight(const struct _p_Rift *rift, PetscInt i)
{
  static const PetscInt64 w[RIFT_NUM_PHASES] = {4, 1, 8}; /* water, wall (only its pressure), rock: measured */
  if (rift->fid_asleep >= 0 && rift->st->field[rift->fid_asleep][i] != 0) return 1;
  return w[rift->st->phase[i]];
}
PETSC_INTERN PetscErrorCode RiftParticlesSetUp(Rift);
PETSC_INTERN PetscErrorCode RiftRelaxSetFromOptions_Private(Rift, PetscOptionItems *);
PETSC_INTERN PetscErrorCode RiftRelaxSetUp_Private(Rift, PetscBool beforeload);
PETSC_INTERN PetscErrorCode RiftRelaxSolve_Private(Rift);
PETSC_INTERN PetscErrorCode RiftRelaxPostStep_Private(Rift);
PETSC_INTERN PetscErrorCode RiftRelaxView_Private(Rift, PetscViewer);
PETSC_INTERN PetscErrorCode RiftNeighborsBuild(Rift);
PETSC_INTERN PetscErrorCode RiftRedistribute(Rift, PetscBool fromxref);
PETSC_INTERN PetscErrorCode RiftCensus(Rift, const char when[]);
PETSC_INTERN PetscErrorCode RiftOpenFacesSetUp_Private(Rift);
PETSC_INTERN PetscErrorCode RiftFaceOf_Private(Rift, const PetscReal x[], PetscInt *face);
PETSC_INTERN PetscErrorCode RiftDomainError_Private(Rift, PetscInt bad, const PetscReal x[], PetscInt step);
PETSC_INTERN PetscErrorCode RiftPairStoresDrop_Private(Rift, const std::vector<char> &gone, const std::vector<PetscInt64> &gonegid);
PETSC_INTERN PetscErrorCode RiftOutflowBook_Private(Rift, std::vector<char> &gone, PetscInt64 *nleave);
PETSC_INTERN PetscErrorCode RiftOpenFacesView_Private(Rift, PetscViewer);
PETSC_INTERN PetscErrorCode RiftWallLeakCheck_Private(Rift, PetscInt step);
/* whether any face of the domain is open (RiftSetFaceOpen) */
static inline PetscBool RiftAnyFaceOpen(const struct _p_Rift *rift)
{
  for (PetscInt f = 0; f < 2 * rift->dim; f++)
    if (rift->open[f]) return PETSC_TRUE;
  return PETSC_FALSE;
}
#define RIFT_SLAB 10
PETSC_INTERN PetscErrorCode RiftRemovedSummary_Private(Rift, char line[], size_t len);
PETSC_INTERN PetscErrorCode RiftGhostsUpdateState(Rift, const PetscReal *x, PetscReal *yghost);
PETSC_INTERN PetscErrorCode RiftGhostsUpdatePacked(Rift, PetscReal *arr, PetscInt stride, PetscInt off, PetscInt n);
PETSC_INTERN PetscErrorCode RiftDecompView(Rift, PetscViewer);
PETSC_INTERN PetscErrorCode RiftParallelDestroy(Rift);
PETSC_INTERN PetscErrorCode RiftCheckpointLoad(Rift);
PETSC_INTERN PetscErrorCode RiftCheckpointRestoreTS(Rift);
PETSC_INTERN PetscErrorCode TSRiftKDKGetRates_Private(TS, Vec *F0, Vec *Y, PetscBool *fsal);
PETSC_INTERN PetscErrorCode TSRiftKDKSetRates_Private(TS, const PetscReal *F0, const PetscReal *Y);
PETSC_INTERN PetscErrorCode RiftNeighborsCheck(Rift, const PetscReal *X, PetscReal dt, PetscBool *rebuild);
PETSC_INTERN PetscErrorCode RiftKDKFinalKick_Private(Rift, PetscReal *x, const PetscReal *f, PetscReal hdt, PetscReal dt, PetscInt np);
PETSC_INTERN PetscErrorCode RiftRHSFunction(TS, PetscReal, Vec, Vec, void *);
PETSC_INTERN PetscErrorCode RiftTSRegisterAll(void);
PETSC_INTERN PetscErrorCode RiftSceneRegisterAll(void);
PETSC_INTERN PetscErrorCode RiftPhysicsRegisterAll(void);
PETSC_INTERN PetscErrorCode RiftKernelRegisterAll(void);
PETSC_INTERN PetscErrorCode RiftCheckState(Rift, PetscInt step);
PETSC_INTERN PetscErrorCode RiftRunMonitors(Rift, PetscInt, PetscReal);
PETSC_INTERN PetscErrorCode RiftOutputSetUp(Rift);
PETSC_INTERN PetscErrorCode RiftSyncStateToSwarm(Rift);
PETSC_INTERN PetscErrorCode RiftStateCreate(Rift, PetscInt n, Vec *);
PETSC_INTERN PetscErrorCode RiftParticleError(Rift, PetscInt bad, const PetscReal *x, PetscErrorCode, const char what[], PetscInt step);
PETSC_INTERN PetscErrorCode RiftParticleLocate_Private(Rift, PetscInt bad, const PetscReal *x, PetscInt64 *gid, PetscReal pos[4]);
PETSC_INTERN PetscErrorCode RiftMonitorSetFromOptions(Rift);
PETSC_INTERN PetscErrorCode RiftProgressSetFromOptions_Private(Rift, PetscOptionItems *);
/* Whether an option's value says "off" (0, false, no, off): for options that take a value or nothing and were once
   booleans (-rift_view, -rift_monitor_progress) */
static inline PetscBool RiftOptionValueIsOff(const char v[])
{
  for (const char *f : {"0", "false", "no", "off"}) {
    PetscBool eq = PETSC_FALSE;
    if (PetscStrcasecmp(v, f, &eq) == 0 && eq) return PETSC_TRUE;
  }
  return PETSC_FALSE;
}
PETSC_INTERN PetscErrorCode RiftPassOptionsPrefix_Private(Rift);
/* the TS hooks RiftSetUp() installs (riftsolve.cxx) */
PETSC_INTERN PetscErrorCode RiftTSMonitor_Private(TS, PetscInt, PetscReal, Vec, void *);
PETSC_INTERN PetscErrorCode RiftTSPreStep_Private(TS);
PETSC_INTERN PetscErrorCode RiftTSPostStep_Private(TS);
PETSC_INTERN PetscErrorCode RiftRockGetReactions_Private(Rift, PetscReal f[]);
PETSC_INTERN PetscErrorCode RiftCSVTrimForRestart(Rift, const char file[], PetscInt tcol, PetscBool *append);

/* The cell grid of the neighbour search: cells of size support + skin anchored one cell below the
   domain's low corner (rank independent; ghosts and periodic images lie within one cell outside). */
typedef struct {
  PetscReal lo[3], cs;
  PetscInt  nc[3], ntot, dim;
} RiftCellGrid;
static inline void RiftCellGridSetUp(Rift rift, RiftCellGrid *g)
{
  g->dim  = rift->dim;
  g->cs   = rift->rc + RiftMaxSkin(rift) * rift->dp;
  g->ntot = 1;
  for (PetscInt d = 0; d < 3; d++) {
    g->lo[d] = 0;
    g->nc[d] = 1;
  }
  for (PetscInt d = 0; d < rift->dim; d++) {
    g->lo[d] = rift->lo[d] - g->cs;
    g->nc[d] = (PetscInt)std::floor((rift->hi[d] - rift->lo[d] + 2 * g->cs) / g->cs) + 1;
    g->ntot *= g->nc[d];
  }
}
PETSC_INTERN const PetscInt *RiftCellRanks(Rift, const RiftCellGrid *);
PETSC_INTERN void            RiftSortByCell(const RiftCellGrid *, const PetscInt *crank, const PetscReal *x, const PetscInt64 *gid, PetscInt n, std::vector<PetscInt> &cellof, std::vector<PetscInt> &start, std::vector<PetscInt> &order);
static inline PetscInt RiftCellIndex(const RiftCellGrid *g, const PetscReal *x)
{
  PetscInt c = 0, stride = 1;
  for (PetscInt d = 0; d < g->dim; d++) {
    PetscInt ic = (PetscInt)std::floor((x[d] - g->lo[d]) / g->cs);
    ic          = PetscMin(PetscMax(ic, 0), g->nc[d] - 1);
    c += ic * stride;
    stride *= g->nc[d];
  }
  return c;
}

/* ---- kernels for the hot loops (docs/physics.md §1).  q = r/h; W, dW/dq normalised for h = 1. */
/* Each kernel also gives W and dW/dq together without branches (WdW, written with max() so that a loop over
   pairs vectorises: docs/performance.md); simd says whether it does. */
template <int D>
struct RiftCubic {
  static constexpr PetscReal support = 2.0;
  static constexpr bool      simd    = true;
  template <typename T> /* double, or float for the mixed-precision trial (-rift_rock_mixed_precision) */
  static inline void WdW(T q, T &w, T &dw)
  { /* 0.25 (2 - q)+^3 - (1 - q)+^3 is the spline on both pieces */
    const T t = std::max((T)2 - q, (T)0), u = std::max((T)1 - q, (T)0), s = (T)sigma();
    w  = s * ((T)0.25 * t * t * t - u * u * u);
    dw = s * ((T)3 * u * u - (T)0.75 * t * t);
  }
  static constexpr PetscReal sigma() { return D == 2 ? 10.0 / (7.0 * M_PI) : 1.0 / M_PI; }
  static inline PetscReal W(PetscReal q)
  {
    if (q < 1.0) return sigma() * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) { const PetscReal t = 2.0 - q; return sigma() * 0.25 * t * t * t; }
    return 0.0;
  }
  static inline PetscReal dW(PetscReal q)
  {
    if (q < 1.0) return sigma() * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) { const PetscReal t = 2.0 - q; return -sigma() * 0.75 * t * t; }
    return 0.0;
  }
};
/* Wendland C2 (Wendland 1995), support 2h; dimension 2 or 3 */
template <int D>
struct RiftWendland {
  static constexpr PetscReal support = 2.0;
  static constexpr bool      simd    = true;
  template <typename T>
  static inline void WdW(T q, T &w, T &dw)
  {
    const T t = std::max((T)1 - (T)0.5 * q, (T)0), t3 = t * t * t, s = (T)sigma();
    w  = s * t3 * t * ((T)2 * q + (T)1);
    dw = (T)-5 * s * q * t3;
  }
  static constexpr PetscReal sigma() { return D == 2 ? 7.0 / (4.0 * M_PI) : 21.0 / (16.0 * M_PI); }
  static inline PetscReal W(PetscReal q)
  {
    if (q >= 2.0) return 0.0;
    const PetscReal t = 1.0 - 0.5 * q, t2 = t * t;
    return sigma() * t2 * t2 * (2.0 * q + 1.0);
  }
  static inline PetscReal dW(PetscReal q)
  {
    if (q >= 2.0) return 0.0;
    const PetscReal t = 1.0 - 0.5 * q;
    return -5.0 * sigma() * q * t * t * t;
  }
};
/* quintic spline (Morris 1996), support 3h */
template <int D>
struct RiftQuintic {
  static constexpr PetscReal support = 3.0;
  static constexpr bool      simd    = true;
  template <typename T>
  static inline void WdW(T q, T &w, T &dw)
  {
    const T a = std::max((T)3 - q, (T)0), b = std::max((T)2 - q, (T)0), c = std::max((T)1 - q, (T)0), s = (T)sigma();
    const T a4 = a * a * a * a, b4 = b * b * b * b, c4 = c * c * c * c;
    w  = s * (a4 * a - (T)6 * b4 * b + (T)15 * c4 * c);
    dw = s * ((T)-5 * a4 + (T)30 * b4 - (T)75 * c4);
  }
  static constexpr PetscReal sigma() { return D == 2 ? 7.0 / (478.0 * M_PI) : 1.0 / (120.0 * M_PI); /* 3D: exact (Liu & Liu print 3/(359 pi), 0.28 % off) */ }
  static inline PetscReal W(PetscReal q)
  {
    if (q >= 3.0) return 0.0;
    const PetscReal a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
    PetscReal       w = a * a * a * a * a;
    if (q < 2.0) w -= 6.0 * b * b * b * b * b;
    if (q < 1.0) w += 15.0 * c * c * c * c * c;
    return sigma() * w;
  }
  static inline PetscReal dW(PetscReal q)
  {
    if (q >= 3.0) return 0.0;
    const PetscReal a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
    PetscReal       w = -5.0 * a * a * a * a;
    if (q < 2.0) w += 30.0 * b * b * b * b;
    if (q < 1.0) w -= 75.0 * c * c * c * c;
    return sigma() * w;
  }
};
/* user kernel through function pointers */
struct RiftUserKernelRef {
  static thread_local const RiftKernelFunctions *f;
};
template <int D>
struct RiftUserKernel {
  static constexpr bool simd = false;
  static inline void    WdW(PetscReal q, PetscReal &w, PetscReal &dw) { w = W(q), dw = dW(q); }
  static inline PetscReal W(PetscReal q) { return RiftUserKernelRef::f->W(q, D); }
  static inline PetscReal dW(PetscReal q) { return RiftUserKernelRef::f->dW(q, D); }
};

/* The generalised wall of Adami, Hu & Adams (2012), shared by the fixed walls and by rock next to
   water (docs/physics.md §4, §5): over the water neighbours a of the packed particle i,
   sw = sum W_ia, sp = sum (P_a + rho_a (g - a_i).x_ia) W_ia and, if sv, sv = sum v_a W_ia; the wall
   pressure is sp/sw.  a_i is the wall's own acceleration (NULL: a fixed wall).  The hot array holds
   P/rho^2 of the water. */
template <int D, class K>
static inline void RiftAdamiSums(Rift rift, PetscReal h, const PetscReal *hot, PetscInt i, const PetscReal *ai, PetscReal *sw, PetscReal *sp, PetscReal *sv)
{
  PetscReal ga[D];
  for (PetscInt d = 0; d < D; d++) ga[d] = rift->g[d] - (ai ? ai[d] : 0.0);
  const PetscInt   NP = RIFT_NUM_PHASES, HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HP = RIFT_HOT_P(D);
  const PetscInt  *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data();
  const PetscReal  ih = 1.0 / h, rch = rift->kernel.f.support * h, rc2 = rch * rch, f0 = 1.0 / std::pow(h, (PetscReal)D), *yi = hot + i * HS;
  PetscReal        w = 0, p = 0;
  if (sv)
    for (PetscInt d = 0; d < D; d++) sv[d] = 0;
  for (PetscInt k = off[i * NP + RIFT_PHASE_WATER]; k < off[i * NP + RIFT_PHASE_WATER + 1]; k++) {
    const PetscReal *ya = hot + nbr[k] * HS;
    PetscReal        r2 = 0, gx = 0;
    for (PetscInt d = 0; d < D; d++) {
      const PetscReal dx = yi[d] - ya[d]; /* x_ia */
      r2 += dx * dx;
      gx += ga[d] * dx;
    }
    if (r2 >= rc2) continue;
    const PetscReal W = K::W(std::sqrt(r2) * ih) * f0;
    w += W;
    p += (ya[HP] * ya[HR] * ya[HR] + ya[HR] * gx) * W;
    if (sv)
      for (PetscInt d = 0; d < D; d++) sv[d] += ya[HV + d] * W;
  }
  *sw = w, *sp = p;
}

/* Calls FUNC<D, Kernel>(args) for the run's dimension and kernel: one switch outside the hot loop. */
#define RIFT_DISPATCH(rift, FUNC, ...) \
  do { \
    RiftUserKernelRef::f = &(rift)->kernel.f; \
    if ((rift)->dim == 2) { \
      switch ((rift)->kernel.kind) { \
      case RIFT_KERNEL_CUBIC: PetscCall(FUNC<2, RiftCubic<2>>(__VA_ARGS__)); break; \
      case RIFT_KERNEL_WENDLAND: PetscCall(FUNC<2, RiftWendland<2>>(__VA_ARGS__)); break; \
      case RIFT_KERNEL_QUINTIC: PetscCall(FUNC<2, RiftQuintic<2>>(__VA_ARGS__)); break; \
      default: PetscCall(FUNC<2, RiftUserKernel<2>>(__VA_ARGS__)); \
      } \
    } else if ((rift)->dim == 3) { \
      switch ((rift)->kernel.kind) { \
      case RIFT_KERNEL_CUBIC: PetscCall(FUNC<3, RiftCubic<3>>(__VA_ARGS__)); break; \
      case RIFT_KERNEL_WENDLAND: PetscCall(FUNC<3, RiftWendland<3>>(__VA_ARGS__)); break; \
      case RIFT_KERNEL_QUINTIC: PetscCall(FUNC<3, RiftQuintic<3>>(__VA_ARGS__)); break; \
      default: PetscCall(FUNC<3, RiftUserKernel<3>>(__VA_ARGS__)); \
      } \
    } else SETERRQ(PetscObjectComm((PetscObject)(rift)), PETSC_ERR_SUP, "Rift supports dimension 2 or 3, not %" PetscInt_FMT, (rift)->dim); \
  } while (0)

static inline PetscReal RiftPairSkin(const struct _p_Rift *rift, PetscInt a, PetscInt b)
{
  return 0.5 * (rift->st->nb.skinph[a] + rift->st->nb.skinph[b]);
}
static inline PetscReal RiftMaxSkin(const struct _p_Rift *rift)
{
  PetscReal s = 0;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) s = PetscMax(s, rift->st->nb.skinph[p]);
  return s;
}

#endif
