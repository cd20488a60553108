/** @file rift.h
 * @brief Rift: SPH rock fracture, contact and water inrush on PETSc.  Public API.
 *
 * The reference of each function is its doc block at its definition in src/ (tests/check_docblocks.py fails the
 * build on a public function without one); `cmake --build build --target docs` turns them into HTML. */
#ifndef RIFT_H
#define RIFT_H

#include <petscts.h>
#include <petscdmswarm.h>

#if defined(__cplusplus)
extern "C" {
#endif

/** @brief Rift - a particle simulation: one DMSwarm, one TS, the physics modules its scene calls for
 * (RiftCreate(), RiftSetFromOptions(), RiftSolve(), RiftDestroy()). */
typedef struct _p_Rift *Rift;

/** @brief RiftPhysics - one physics module (water, wall, gravity, ...); a scene switches it on (RiftAddPhysics()). */
typedef struct _p_RiftPhysics *RiftPhysics;

PETSC_EXTERN PetscClassId RIFT_CLASSID;        /**< class id of Rift objects (RiftInitializePackage()) */
PETSC_EXTERN PetscClassId RIFTPHYSICS_CLASSID; /**< class id of RiftPhysics objects */

/** @brief Particle phases.  The neighbour lists of every particle are split by phase. */
typedef enum {
  RIFT_PHASE_WATER = 0, /**< water (the water module) */
  RIFT_PHASE_WALL  = 1, /**< fixed boundary particles of the water (Adami walls: the wall module) */
  RIFT_PHASE_ROCK  = 2, /**< rock, intact or broken, free or in a motion group (the rock module) */
  RIFT_NUM_PHASES  = 3  /**< the number of phases */
} RiftPhase;
PETSC_EXTERN const char *const RiftPhases[]; /**< the phases' names "water", "wall", "rock" (then "RiftPhase", "RIFT_PHASE_", NULL) */

/** @brief The faces of the domain box: RiftSetFaceOpen() declares one open (particles that leave through it are removed). */
typedef enum {
  RIFT_FACE_XMIN = 0, /**< x = lo[0] */
  RIFT_FACE_XMAX = 1, /**< x = hi[0] */
  RIFT_FACE_YMIN = 2, /**< y = lo[1] */
  RIFT_FACE_YMAX = 3, /**< y = hi[1] */
  RIFT_FACE_ZMIN = 4, /**< z = lo[2] (3D) */
  RIFT_FACE_ZMAX = 5, /**< z = hi[2] (3D) */
  RIFT_NUM_FACES = 6  /**< the number of faces of a 3D box */
} RiftFace;
PETSC_EXTERN const char *const RiftFaces[]; /**< the faces' names "xmin", ..., "zmax" (then "RiftFace", "RIFT_FACE_", NULL) */

/** @brief A scene: a RIFTSCENE* name or one registered with RiftSceneRegister() (RiftSetSceneType(), -rift_scene). */
typedef const char *RiftSceneType;
#define RIFTSCENETANK     "tank"
#define RIFTSCENEDAMBREAK "dambreak"
#define RIFTSCENECHANNEL  "channel"
#define RIFTSCENEPLATE    "plate"
#define RIFTSCENEWATERPLATE "waterplate"
#define RIFTSCENETENSION "tension"
#define RIFTSCENEBLOCKS "blocks"
#define RIFTSCENERINGS "rings"
#define RIFTSCENEINCLINE "incline"
#define RIFTSCENECOMPRESSION "compression"
#define RIFTSCENEDISC "disc"
#define RIFTSCENEHYDROFRAC "hydrofrac"
#define RIFTSCENEGATE "gate"
#define RIFTSCENESLIT      "slit"
#define RIFTSCENETUNNEL    "tunnel"
/* The tunnel scene's own API (its geometry as built) is in rifttunnel.h. */

/** @brief A smoothing kernel: a RIFTKERNEL* name or one registered with RiftKernelRegister() (RiftSetKernelType(), -rift_kernel). */
typedef const char *RiftKernelType;
#define RIFTKERNELCUBIC    "cubic"
#define RIFTKERNELWENDLAND "wendland"
#define RIFTKERNELQUINTIC  "quintic"

/** @brief A physics module: a RIFTPHYSICS* name or one registered with RiftPhysicsRegister() (RiftAddPhysics()). */
typedef const char *RiftPhysicsType;
#define RIFTPHYSICSWATER   "water"
#define RIFTPHYSICSWALL    "wall"
#define RIFTPHYSICSGRAVITY "gravity"
#define RIFTPHYSICSROCK    "rock"
#define RIFTPHYSICSCONTACT "contact"
#define RIFTPHYSICSCOUPLING "coupling" /* added by RiftAddPhysics() with the second of water and rock */

/* TS and TSAdapt types Rift registers */
#define TSRIFTKDK    "riftkdk"
#define TSADAPTRIFT  "rift"

PETSC_EXTERN PetscErrorCode TSRiftKDKSetBlockLayout(TS ts, PetscInt bs, PetscInt dim, PetscInt xoff, PetscInt voff);

/* ---- package */
PETSC_EXTERN PetscErrorCode RiftInitializePackage(void);
PETSC_EXTERN PetscErrorCode RiftFinalizePackage(void);

/* ---- the Rift object */
PETSC_EXTERN PetscErrorCode RiftCreate(MPI_Comm comm, Rift *out);
PETSC_EXTERN PetscErrorCode RiftSetSceneType(Rift rift, RiftSceneType type);
PETSC_EXTERN PetscErrorCode RiftGetSceneType(Rift rift, RiftSceneType *type);
PETSC_EXTERN PetscErrorCode RiftSetKernelType(Rift rift, RiftKernelType type);
PETSC_EXTERN PetscErrorCode RiftSetRockCFL(Rift rift, PetscReal cfl);
PETSC_EXTERN PetscErrorCode RiftSetFromOptions(Rift rift);
PETSC_EXTERN PetscErrorCode RiftSetOptionsPrefix(Rift rift, const char prefix[]);
PETSC_EXTERN PetscErrorCode RiftAppendOptionsPrefix(Rift rift, const char prefix[]);
PETSC_EXTERN PetscErrorCode RiftGetOptionsPrefix(Rift rift, const char *prefix[]);
PETSC_EXTERN PetscErrorCode RiftViewFromOptions(Rift rift, PetscObject obj, const char name[]);
PETSC_EXTERN PetscErrorCode RiftSetUp(Rift rift);
PETSC_EXTERN PetscErrorCode RiftSolve(Rift rift);
PETSC_EXTERN PetscErrorCode RiftSetRelaxation(Rift rift, PetscReal tmax, PetscReal damping, PetscReal speed, const char file[]);
PETSC_EXTERN PetscErrorCode RiftGetRelaxation(Rift rift, PetscBool *done, PetscBool *loaded, PetscReal *t, PetscInt *steps, PetscReal *vmax, PetscBool *held);
PETSC_EXTERN PetscErrorCode RiftSetRelaxationWater(Rift rift, PetscBool held, PetscReal speed);
PETSC_EXTERN PetscErrorCode RiftSetRelaxationFailure(Rift rift, PetscBool failure);
PETSC_EXTERN PetscErrorCode RiftGetRelaxationSettings(Rift rift, PetscReal *tmax, PetscReal *damping, PetscReal *speed, PetscReal *speed_water, PetscBool *failure, PetscBool *held);
/** @brief RiftPreStagePoint - where the pre-stage hook of a scene is called (RiftSetPreStageHook(); docs/starts.md).
 * Not called when the relaxed state is read from a file: the file holds the state the END call made. */
typedef enum { RIFT_PRESTAGE_BEGIN, RIFT_PRESTAGE_STEP, RIFT_PRESTAGE_END, RIFT_PRESTAGE_SETUP } RiftPreStagePoint;
PETSC_EXTERN PetscErrorCode RiftSetPreStageHook(Rift rift, PetscErrorCode (*hook)(Rift, RiftPreStagePoint, PetscBool *, void *), void *ctx, PetscErrorCode (*destroy)(void **));
PETSC_EXTERN PetscErrorCode RiftView(Rift rift, PetscViewer viewer);
PETSC_EXTERN PetscErrorCode RiftDestroy(Rift *rift);
PETSC_EXTERN PetscErrorCode RiftGetTS(Rift rift, TS *ts);
PETSC_EXTERN PetscErrorCode RiftGetSwarm(Rift rift, DM *sw);
PETSC_EXTERN PetscErrorCode RiftGetDimension(Rift rift, PetscInt *dim);
PETSC_EXTERN PetscErrorCode RiftGetTime(Rift rift, PetscReal *t);
PETSC_EXTERN PetscErrorCode RiftGetStepNumber(Rift rift, PetscInt *s);
/* Ends RiftSolve() after the next completed step; a call on any rank stops all of them. */
PETSC_EXTERN PetscErrorCode RiftStop(Rift rift);
PETSC_EXTERN PetscErrorCode RiftHasPhysics(Rift rift, RiftPhysicsType type, PetscBool *has);

/* ---- registries (users add their own) */
PETSC_EXTERN PetscFunctionList RiftSceneList;   /**< the scenes (RiftSceneRegister()) */
PETSC_EXTERN PetscFunctionList RiftKernelList;  /**< the smoothing kernels (RiftKernelRegister()) */
PETSC_EXTERN PetscFunctionList RiftPhysicsList; /**< the physics modules (RiftPhysicsRegister()) */
PETSC_EXTERN PetscErrorCode    RiftSceneRegister(const char name[], PetscErrorCode (*setup)(Rift));
PETSC_EXTERN PetscErrorCode    RiftPhysicsRegister(const char name[], PetscErrorCode (*create)(RiftPhysics));
PETSC_EXTERN PetscErrorCode    RiftPhysicsGetLogEvent(RiftPhysicsType type, PetscLogEvent *event);
PETSC_EXTERN PetscErrorCode    RiftPhysicsSetRunAfter(RiftPhysics p, RiftPhysicsType type);

/** @brief RiftKernelFunctions - a user kernel (RiftKernelRegister()): W(q) and dW/dq for q = r/h, normalised for
 * dimension dim and h = 1 (Rift scales by h^-dim and h^-(dim+1)). */
typedef struct {
  PetscReal support;                          /**< the radius of the support, in units of h */
  PetscReal (*W)(PetscReal q, PetscInt dim);  /**< W(q) for h = 1 in dimension dim */
  PetscReal (*dW)(PetscReal q, PetscInt dim); /**< dW/dq for h = 1 in dimension dim */
} RiftKernelFunctions;
PETSC_EXTERN PetscErrorCode RiftKernelRegister(const char name[], PetscErrorCode (*create)(RiftKernelFunctions *));
PETSC_EXTERN PetscErrorCode RiftKernelEvaluate(Rift rift, PetscReal r, PetscReal *W, PetscReal *dWdr);

/* ---- scene building: called by a scene's setup function (or by a user program before RiftSetUp) */
PETSC_EXTERN PetscErrorCode RiftSetDimension(Rift rift, PetscInt dim);
PETSC_EXTERN PetscErrorCode RiftSetDomain(Rift rift, const PetscReal lo[], const PetscReal hi[]);
PETSC_EXTERN PetscErrorCode RiftGetDomain(Rift rift, PetscReal lo[], PetscReal hi[]);
PETSC_EXTERN PetscErrorCode RiftSetSpacing(Rift rift, PetscReal dp, PetscReal hfac);
/* The scene's h/dp of the water or the rock phase (a pair uses the larger h); -rift_h_over_dp_water|rock override. */
PETSC_EXTERN PetscErrorCode RiftSetPhaseSmoothing(Rift rift, RiftPhase phase, PetscReal hfac);
PETSC_EXTERN PetscErrorCode RiftGetSpacing(Rift rift, PetscReal *dp, PetscReal *h);
/* h/dp of a phase (water or rock; walls take the water's) */
PETSC_EXTERN PetscErrorCode RiftGetPhaseSmoothing(Rift rift, RiftPhase phase, PetscReal *h_over_dp);
PETSC_EXTERN PetscErrorCode RiftSetGravity(Rift rift, const PetscReal g[]);
PETSC_EXTERN PetscErrorCode RiftGetGravity(Rift rift, PetscReal g[]);
/* Time-dependent gravity: g = fn(t) at every right-hand side (loading ramps, tilting); NULL: constant. */
PETSC_EXTERN PetscErrorCode RiftSetGravityFunction(Rift rift, PetscErrorCode (*fn)(PetscReal, PetscReal[], void *), void *ctx, PetscErrorCode (*destroy)(void **));
PETSC_EXTERN PetscErrorCode RiftAddPhysics(Rift rift, RiftPhysicsType type);
PETSC_EXTERN PetscErrorCode RiftGetPhysics(Rift rift, RiftPhysicsType type, RiftPhysics *p);
/* Adds particles (collective; every rank passes the same list; gid = order of addition); v, p0 may be NULL. */
PETSC_EXTERN PetscErrorCode RiftAddParticles(Rift rift, RiftPhase phase, PetscInt n, const PetscReal x[], const PetscReal v[], const PetscReal p0[]);
/* Adds lattice particles with spacing dp at (lo + (i+1/2) dp) inside the box [lo, hi). */
PETSC_EXTERN PetscErrorCode RiftCheckParticleBudget(Rift rift, PetscReal n, const char what[]);
PETSC_EXTERN PetscErrorCode RiftAddLatticeBox(Rift rift, RiftPhase phase, const PetscReal lo[], const PetscReal hi[], PetscInt *nadded);
/* Adds nl layers of wall particles outside the box [lo, hi] on the faces of the mask (bit 2d: low face of d, 2d+1: high). */
PETSC_EXTERN PetscErrorCode RiftAddWallLayers(Rift rift, const PetscReal lo[], const PetscReal hi[], PetscInt nl, PetscInt mask, PetscInt *nadded);
PETSC_EXTERN PetscErrorCode RiftGetNumLayers(Rift rift, PetscInt *n);
/* Periodic directions (per[d] for d < dim): particles leaving one face enter at the other. */
PETSC_EXTERN PetscErrorCode RiftSetPeriodic(Rift rift, const PetscBool per[]);
PETSC_EXTERN PetscErrorCode RiftGetPeriodic(Rift rift, PetscBool per[]);
/* Open faces of the domain: a particle that leaves through one is removed and counted (docs/boundaries.md). */
PETSC_EXTERN PetscErrorCode RiftSetFaceOpen(Rift rift, RiftFace face, PetscBool open);
PETSC_EXTERN PetscErrorCode RiftGetFaceOpen(Rift rift, RiftFace face, PetscBool *open);
PETSC_EXTERN PetscErrorCode RiftSetDefaultFinalTime(Rift rift, PetscReal t);
/* A scene's private data and view (called by the scene's set-up function) */
PETSC_EXTERN PetscErrorCode RiftSceneSetContext(Rift rift, void *ctx, PetscErrorCode (*destroy)(void **));
PETSC_EXTERN PetscErrorCode RiftSceneGetContext(Rift rift, void *ctx);
PETSC_EXTERN PetscErrorCode RiftSceneSetView(Rift rift, PetscErrorCode (*view)(Rift, PetscViewer));

/* Water (delta-WCSPH) parameters; defaults the scene sets, options override. */
PETSC_EXTERN PetscErrorCode RiftWaterSetReference(Rift rift, PetscReal rho0, PetscReal c0);
PETSC_EXTERN PetscErrorCode RiftWaterGetReference(Rift rift, PetscReal *rho0, PetscReal *c0);
/* The scene's artificial viscosity of water (alpha, beta; default 0.02, 0); -rift_water_alpha|beta override. */
PETSC_EXTERN PetscErrorCode RiftWaterSetViscosity(Rift rift, PetscReal alpha, PetscReal beta);
PETSC_EXTERN PetscErrorCode RiftWaterSetPressureFloor(Rift rift, PetscReal pfloor);

/* ---- rock */
/** @brief RiftRockMaterial - material of the rock phase (docs/physics.md §2-3; RiftRockSetMaterial()): the scene sets
 * it, the options -rift_rock_rho0, -rift_rock_E, ... override it.  Angles in degrees; strength_reduction K divides c
 * and R_t. */
typedef struct {
  PetscReal rho0, E, nu;                 /* kg/m^3, Pa, - */
  PetscReal cohesion, tensile, friction; /* c (Pa), R_t (Pa), phi (degrees) */
  PetscReal strength_reduction;          /**< K: c -> c/K, R_t -> R_t/K (-rift_rock_strength_reduction) */
} RiftRockMaterial;
PETSC_EXTERN PetscErrorCode RiftRockSetMaterial(Rift rift, const RiftRockMaterial *m);
PETSC_EXTERN PetscErrorCode RiftRockGetMaterial(Rift rift, RiftRockMaterial *m);
/* Failure and cracking on (default) or off (elastic rock); -rift_rock_failure overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetFailure(Rift rift, PetscBool on);
/* The scene's artificial viscosity of rock (Monaghan alpha, beta; default 1, 1); -rift_rock_alpha|beta override. */
PETSC_EXTERN PetscErrorCode RiftRockSetViscosity(Rift rift, PetscReal alpha, PetscReal beta);
/* The scene's water-DP repulsion strength chi (m^2/s^2; default the water's c0^2); -rift_coupling_chi overrides. */
PETSC_EXTERN PetscErrorCode RiftCouplingSetRepulsion(Rift rift, PetscReal chi);
/* Broken particles meet the water as moving walls like intact rock (no repulsion); -rift_coupling_broken_wall. */
PETSC_EXTERN PetscErrorCode RiftCouplingSetBrokenAsWall(Rift rift, PetscBool on);
/* The scene's artificial-stress epsilon (default 0.3; 0: off); -rift_rock_artificial_stress overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetArtificialStress(Rift rift, PetscReal eps);
/* Initial stress of the rock particles (tension positive; 2D xx, yy, xy, zz; 3D xx, yy, zz, xy, xz,
   yz) from a function of position, e.g. geostatic; it sets the density (pressure) and the
   deviatoric stress.  Without it rock starts from the staged pressure p0 and no deviatoric stress. */
PETSC_EXTERN PetscErrorCode RiftRockSetInitialStress(Rift rift, PetscErrorCode (*fn)(const PetscReal[], PetscReal[], void *), void *ctx);
/* A pre-existing crack of zero aperture from x0 to x1 (2D; a flaw, a slit): no kernel bond crosses
   it (contact acts across it instead).  With pressure p > 0 (Pa) its faces carry a uniform
   pressure, as of a fluid at p filling it: each rock particle within dp of the cut line (the first
   row on each side) is pushed away from it by p dp.  Call in the scene, any number of times. */
PETSC_EXTERN PetscErrorCode RiftRockAddCut(Rift rift, const PetscReal x0[], const PetscReal x1[], PetscReal pressure);
/* A clamp face: the plane x[axis] = x0 through the column of fixed rock of motion group g next to the free rock; with
   -rift_rock_clamp_mirror the clamp particles near it take the reversed velocity of their mirror images in the
   pair loop (docs/bending.md).  Call in the scene, once per face. */
PETSC_EXTERN PetscErrorCode RiftRockAddClampFace(Rift rift, PetscInt group, PetscInt axis, PetscReal x0);
/* Whether the mirror clamp acts (then a clamped span ends on the held column, dp/2 beyond where the lattices meet). */
PETSC_EXTERN PetscErrorCode RiftRockGetClampMirror(Rift rift, PetscBool *on);
/* The pre-cuts: *n of them, cuts[5 k ...] = x0, y0, x1, y1, p (owned by the Rift). */
PETSC_EXTERN PetscErrorCode RiftRockGetCuts(Rift rift, PetscInt *n, const PetscReal **cuts);
/* The scene's mass-proportional damping of free rock, a -= c v (1/s; default 0): dynamic relaxation
   to a static state.  -rift_rock_damping overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetDamping(Rift rift, PetscReal c);
/* Sleeping far-field rock (docs/performance.md; -rift_rock_sleep). */
PETSC_EXTERN PetscErrorCode RiftRockSetSleep(Rift rift, PetscBool on);
PETSC_EXTERN PetscErrorCode RiftRockGetSleepCount(Rift rift, PetscInt64 *n);
/* Body and motion group (RiftSetBody) of each owned particle; -1 for particles that are not rock. */
PETSC_EXTERN PetscErrorCode RiftRockGetBodies(Rift rift, PetscInt body[], PetscInt group[]);
/* Contact between broken particles and between bodies (docs/physics.md §3): normal stiffness k_n (Pa/m),
   Coulomb friction angle of the contact (degrees); options -rift_contact_* override. */
PETSC_EXTERN PetscErrorCode RiftContactSetParameters(Rift rift, PetscReal kn, PetscReal fric);
/* The scene's number of contact-history slots per particle (most contacts one particle can have;
   default 12, e.g. more for a crushed zone); -rift_contact_slots overrides. */
PETSC_EXTERN PetscErrorCode RiftContactSetSlots(Rift rift, PetscInt nslot);
/* Particles added from now on belong to this body (kernel bonds join particles of one body only;
   different bodies interact by contact) and this motion group: 0 moves freely, g > 0 keeps the
   velocity it was added with (fixed rock: 0; platens) and its reaction force is monitored. */
PETSC_EXTERN PetscErrorCode RiftSetBody(Rift rift, PetscInt body, PetscInt group);
/** @brief RIFT_BODY_DEBRIS - RiftSetBody(rift, RIFT_BODY_DEBRIS, g): the particles added from then on are
 * discontinuous from the start (debris, rubble: no bond, no stress, contact only; damage 4 of RiftRockGetDamage()). */
#define RIFT_BODY_DEBRIS (-1)
/* Force the rest of the scene exerts on the particles of motion group g (> 0), from the last
   right-hand side (collective). */
PETSC_EXTERN PetscErrorCode RiftRockGetReaction(Rift rift, PetscInt g, PetscReal f[]);
/* Cumulative tensile and shear failures (collective). */
PETSC_EXTERN PetscErrorCode RiftRockGetCrackCounts(Rift rift, PetscInt64 *nt, PetscInt64 *ns);
/* Elastic strain energy of intact rock and energy stored in contact springs (collective). */
PETSC_EXTERN PetscErrorCode RiftRockComputeEnergy(Rift rift, PetscReal *eel, PetscReal *ec);
/* Cauchy stress (tension positive) of the owned particles: 2D xx, yy, xy, zz; 3D xx, yy, zz, xy,
   xz, yz; zero for non-rock and broken particles.  sigma has nlocal * (2D: 4, 3D: 6) entries. */
PETSC_EXTERN PetscErrorCode RiftRockGetStress(Rift rift, PetscReal sig[]);
/* Per owned particle: 0 not rock, 1 intact, 2 broken in tension, 3 broken in shear, 4 debris (broken from the start). */
PETSC_EXTERN PetscErrorCode RiftRockGetDamage(Rift rift, PetscInt dmg[]);
/* Per owned particle: max(sigma1/R_t, Mohr-Coulomb ratio) with the reduced strengths, 1 = failure surface; 0 for
   non-rock and broken particles. */
PETSC_EXTERN PetscErrorCode RiftRockGetFailureIndex(Rift rift, PetscReal fi[]);

/* ---- particle access (owned particles; valid between steps) */
PETSC_EXTERN PetscErrorCode RiftGetLocalSize(Rift rift, PetscInt *n);
PETSC_EXTERN PetscErrorCode RiftGetGlobalSize(Rift rift, PetscInt *n);
PETSC_EXTERN PetscErrorCode RiftGetRemoved(Rift rift, RiftPhase phase, PetscInt64 *count, PetscReal *mass);
PETSC_EXTERN PetscErrorCode RiftGetStateLayout(Rift rift, PetscInt *bs, PetscInt *xoff, PetscInt *voff, PetscInt *rhooff);
PETSC_EXTERN PetscErrorCode RiftGetState(Rift rift, const PetscReal **x);
PETSC_EXTERN PetscErrorCode RiftRestoreState(Rift rift, const PetscReal **x);
PETSC_EXTERN PetscErrorCode RiftGetPhases(Rift rift, const PetscInt **p);
PETSC_EXTERN PetscErrorCode RiftGetGlobalIds(Rift rift, const PetscInt64 **g);
PETSC_EXTERN PetscErrorCode RiftGetMasses(Rift rift, const PetscReal **m);
PETSC_EXTERN PetscErrorCode RiftGetPressures(Rift rift, const PetscReal **p);
/** @brief RiftFieldFlag - what a per-particle field of the particle store is (docs/particles.md; RiftGetFieldInfo()).
 * The integrated fields are components of the state (RiftGetState(), at offset off of each block); the others are
 * arrays of bs values per owned particle in local order (RiftGetField()).  Sparse per-pair history (the contact
 * springs) lives in pair stores (RiftGetPairStore()). */
typedef enum {
  RIFT_FIELD_INTEGRATED   = 1 << 0, /**< a component of the TS solution (it has a rate) */
  RIFT_FIELD_MIGRATED     = 1 << 1, /**< follows its particle through migration and reordering */
  RIFT_FIELD_GHOSTED      = 1 << 2, /**< ghost rows carry it (neighbours read it) */
  RIFT_FIELD_CHECKPOINTED = 1 << 3, /**< in checkpoints */
  RIFT_FIELD_WRITTEN      = 1 << 4  /**< in the HDF5 output */
} RiftFieldFlag;
PETSC_EXTERN PetscErrorCode RiftGetNumFields(Rift rift, PetscInt *n);
PETSC_EXTERN PetscErrorCode RiftGetFieldInfo(Rift rift, PetscInt k, const char **name, PetscInt *bs, PetscInt *flags, PetscInt *off);
PETSC_EXTERN PetscErrorCode RiftGetField(Rift rift, const char name[], PetscInt *bs, const PetscReal **values);
PETSC_EXTERN PetscErrorCode RiftGetNumPairStores(Rift rift, PetscInt *n);
PETSC_EXTERN PetscErrorCode RiftGetPairStore(Rift rift, PetscInt k, const char **name, PetscInt *nv, const PetscInt **start, const PetscInt64 **partner, const PetscReal **values);
/* Shepard-normalised SPH interpolation of the water pressure at a point (collective). */
PETSC_EXTERN PetscErrorCode RiftProbePressure(Rift rift, const PetscReal xp[], PetscReal *p);
/* Kinetic and gravitational energy of all mobile particles (collective). */
PETSC_EXTERN PetscErrorCode RiftComputeEnergy(Rift rift, PetscReal *ekin, PetscReal *epot);
/* Largest coordinate of any water particle in each direction (collective). */
PETSC_EXTERN PetscErrorCode RiftComputeWaterExtent(Rift rift, PetscReal xmax[]);
/* Largest stable time step for the current state (CFL, force and viscous limits; collective). */
PETSC_EXTERN PetscErrorCode RiftComputeStableTimeStep(Rift rift, PetscReal *dt);

/* ---- monitors: called after every accepted step (and at the initial state) */
PETSC_EXTERN PetscErrorCode RiftMonitorSet(Rift rift, PetscErrorCode (*fn)(Rift, PetscInt, PetscReal, void *), void *ctx, PetscErrorCode (*destroy)(void **));
/* Opens a CSV file on rank 0 that survives crashes line by line. */
PETSC_EXTERN PetscErrorCode RiftCSVOpen(MPI_Comm comm, const char file[], const char header[], FILE **fp);
PETSC_EXTERN PetscErrorCode RiftCSVContinue(Rift rift, const char file[], const char header[], PetscInt tcol, FILE **fp, PetscBool *continued);

/* ---- output: one HDF5 file per output step plus an XDMF index */
PETSC_EXTERN PetscErrorCode RiftWriteOutput(Rift rift);

/* ---- checkpoint and restart (-rift_restart file): a restart continues bit for bit */
PETSC_EXTERN PetscErrorCode RiftCheckpointWrite(Rift rift, const char file[]);
/* Ghost particles on this rank and particles that migrations moved so far (all ranks). */
PETSC_EXTERN PetscErrorCode RiftGetGhostCount(Rift rift, PetscInt *ng, PetscInt64 *moved);
/* max/mean work per rank after the last redistribution, rebalances and migrations so far. */
PETSC_EXTERN PetscErrorCode RiftGetLoadBalance(Rift rift, PetscReal *imbalance, PetscInt *nrebalance, PetscInt *nmigrate);

#if defined(__cplusplus)
}
#endif
#endif
