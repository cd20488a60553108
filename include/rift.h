/* Rift: SPH rock fracture, contact and water inrush on PETSc.  Public API. */
#ifndef RIFT_H
#define RIFT_H

#include <petscts.h>
#include <petscdmswarm.h>

#if defined(__cplusplus)
extern "C" {
#endif

/*S
  Rift - a particle simulation: one DMSwarm, one TS, the physics modules its scene calls for.
S*/
typedef struct _p_Rift *Rift;

/*S
  RiftPhysics - one physics module (water, wall, gravity, ...); a scene switches it on.
S*/
typedef struct _p_RiftPhysics *RiftPhysics;

PETSC_EXTERN PetscClassId RIFT_CLASSID;
PETSC_EXTERN PetscClassId RIFTPHYSICS_CLASSID;

/* Particle phases.  The neighbour lists of every particle are split by phase. */
typedef enum {
  RIFT_PHASE_WATER = 0,
  RIFT_PHASE_WALL  = 1, /* fixed boundary particles (Adami wall for water, fixed rock) */
  RIFT_PHASE_ROCK  = 2,
  RIFT_NUM_PHASES  = 3
} RiftPhase;
PETSC_EXTERN const char *const RiftPhases[];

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

typedef const char *RiftKernelType;
#define RIFTKERNELCUBIC    "cubic"
#define RIFTKERNELWENDLAND "wendland"
#define RIFTKERNELQUINTIC  "quintic"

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

/* The kick-drift-kick TS needs to know which block components are positions and velocities. */
PETSC_EXTERN PetscErrorCode TSRiftKDKSetBlockLayout(TS, PetscInt bs, PetscInt dim, PetscInt xoff, PetscInt voff);

/* ---- package */
PETSC_EXTERN PetscErrorCode RiftInitializePackage(void);
PETSC_EXTERN PetscErrorCode RiftFinalizePackage(void);

/* ---- the Rift object */
PETSC_EXTERN PetscErrorCode RiftCreate(MPI_Comm, Rift *);
PETSC_EXTERN PetscErrorCode RiftSetSceneType(Rift, RiftSceneType);
PETSC_EXTERN PetscErrorCode RiftGetSceneType(Rift, RiftSceneType *);
PETSC_EXTERN PetscErrorCode RiftSetKernelType(Rift, RiftKernelType);
PETSC_EXTERN PetscErrorCode RiftSetRockCFL(Rift, PetscReal);
PETSC_EXTERN PetscErrorCode RiftSetFromOptions(Rift);
PETSC_EXTERN PetscErrorCode RiftSetOptionsPrefix(Rift rift, const char prefix[]);
PETSC_EXTERN PetscErrorCode RiftAppendOptionsPrefix(Rift rift, const char prefix[]);
PETSC_EXTERN PetscErrorCode RiftGetOptionsPrefix(Rift rift, const char *prefix[]);
PETSC_EXTERN PetscErrorCode RiftViewFromOptions(Rift rift, PetscObject obj, const char name[]);
PETSC_EXTERN PetscErrorCode RiftSetUp(Rift);
PETSC_EXTERN PetscErrorCode RiftSolve(Rift);
PETSC_EXTERN PetscErrorCode RiftSetRelaxation(Rift, PetscReal tmax, PetscReal damping, PetscReal speed, const char file[]);
PETSC_EXTERN PetscErrorCode RiftGetRelaxation(Rift, PetscBool *done, PetscBool *loaded, PetscReal *t, PetscInt *steps, PetscReal *vmax, PetscBool *held);
PETSC_EXTERN PetscErrorCode RiftSetRelaxationWater(Rift, PetscBool held, PetscReal speed);
PETSC_EXTERN PetscErrorCode RiftSetRelaxationFailure(Rift, PetscBool);
PETSC_EXTERN PetscErrorCode RiftGetRelaxationSettings(Rift, PetscReal *tmax, PetscReal *damping, PetscReal *speed, PetscReal *speed_water, PetscBool *failure, PetscBool *held);
/* What the relaxation pre-stage means for a scene's boundary conditions (docs/starts.md): the hook is called when the
   pre-stage begins (RIFT_PRESTAGE_BEGIN, in RiftSetUp before the first rates), after each of its steps
   (RIFT_PRESTAGE_STEP; setting *wait keeps the pre-stage going, e.g. while a load ramps up) and when the event
   begins (RIFT_PRESTAGE_END, before the event's first rates); not when the relaxed state is read from a file (the
   file holds the state the END hook made).  RIFT_PRESTAGE_SETUP: once in RiftSetUp, after the -rift_relax_* options
   were read (they override what the scene set with RiftSetRelaxation()), whether or not a pre-stage will run: the
   scene checks the settings it needs (RiftGetRelaxationSettings()). */
typedef enum { RIFT_PRESTAGE_BEGIN, RIFT_PRESTAGE_STEP, RIFT_PRESTAGE_END, RIFT_PRESTAGE_SETUP } RiftPreStagePoint;
PETSC_EXTERN PetscErrorCode RiftSetPreStageHook(Rift, PetscErrorCode (*)(Rift, RiftPreStagePoint, PetscBool *wait, void *), void *, PetscErrorCode (*)(void **));
PETSC_EXTERN PetscErrorCode RiftView(Rift, PetscViewer);
PETSC_EXTERN PetscErrorCode RiftDestroy(Rift *);
PETSC_EXTERN PetscErrorCode RiftGetTS(Rift, TS *);
PETSC_EXTERN PetscErrorCode RiftGetSwarm(Rift, DM *);
PETSC_EXTERN PetscErrorCode RiftGetDimension(Rift, PetscInt *);
PETSC_EXTERN PetscErrorCode RiftGetTime(Rift, PetscReal *);
PETSC_EXTERN PetscErrorCode RiftGetStepNumber(Rift, PetscInt *);
/* Ends RiftSolve() after the next completed step (a monitor's "the test is over"); a call on any
   rank stops all of them. */
PETSC_EXTERN PetscErrorCode RiftStop(Rift);
PETSC_EXTERN PetscErrorCode RiftHasPhysics(Rift, RiftPhysicsType, PetscBool *);

/* ---- registries (users add their own) */
PETSC_EXTERN PetscFunctionList RiftSceneList;
PETSC_EXTERN PetscFunctionList RiftKernelList;
PETSC_EXTERN PetscFunctionList RiftPhysicsList;
PETSC_EXTERN PetscErrorCode    RiftSceneRegister(const char[], PetscErrorCode (*)(Rift));
PETSC_EXTERN PetscErrorCode    RiftPhysicsRegister(const char[], PetscErrorCode (*)(RiftPhysics));
PETSC_EXTERN PetscErrorCode    RiftPhysicsGetLogEvent(RiftPhysicsType, PetscLogEvent *);
PETSC_EXTERN PetscErrorCode    RiftPhysicsSetRunAfter(RiftPhysics p, RiftPhysicsType type);

/*S
  RiftKernelFunctions - a user kernel: W(q) and dW/dq for q = r/h, normalised for dimension dim
  and h = 1 (Rift scales by h^-dim and h^-(dim+1)); support is the radius in units of h.
S*/
typedef struct {
  PetscReal support;
  PetscReal (*W)(PetscReal q, PetscInt dim);
  PetscReal (*dW)(PetscReal q, PetscInt dim);
} RiftKernelFunctions;
PETSC_EXTERN PetscErrorCode RiftKernelRegister(const char[], PetscErrorCode (*)(RiftKernelFunctions *));
PETSC_EXTERN PetscErrorCode RiftKernelEvaluate(Rift, PetscReal r, PetscReal *W, PetscReal *dWdr);

/* ---- scene building: called by a scene's setup function (or by a user program before RiftSetUp) */
PETSC_EXTERN PetscErrorCode RiftSetDimension(Rift, PetscInt);
PETSC_EXTERN PetscErrorCode RiftSetDomain(Rift, const PetscReal lo[], const PetscReal hi[]);
PETSC_EXTERN PetscErrorCode RiftGetDomain(Rift, PetscReal lo[], PetscReal hi[]);
PETSC_EXTERN PetscErrorCode RiftSetSpacing(Rift, PetscReal dp, PetscReal h_over_dp);
/* The scene's h/dp of the water or the rock phase (a pair uses the larger h); -rift_h_over_dp_water|rock override. */
PETSC_EXTERN PetscErrorCode RiftSetPhaseSmoothing(Rift, RiftPhase, PetscReal h_over_dp);
PETSC_EXTERN PetscErrorCode RiftGetSpacing(Rift, PetscReal *dp, PetscReal *h);
/* h/dp of a phase (water or rock; walls take the water's) */
PETSC_EXTERN PetscErrorCode RiftGetPhaseSmoothing(Rift, RiftPhase, PetscReal *h_over_dp);
PETSC_EXTERN PetscErrorCode RiftSetGravity(Rift, const PetscReal g[]);
PETSC_EXTERN PetscErrorCode RiftGetGravity(Rift, PetscReal g[]);
/* Time-dependent gravity: g = fn(t) at every right-hand side (loading ramps, tilting); NULL: constant. */
PETSC_EXTERN PetscErrorCode RiftSetGravityFunction(Rift, PetscErrorCode (*fn)(PetscReal t, PetscReal g[], void *ctx), void *ctx, PetscErrorCode (*destroy)(void **));
PETSC_EXTERN PetscErrorCode RiftAddPhysics(Rift, RiftPhysicsType);
PETSC_EXTERN PetscErrorCode RiftGetPhysics(Rift, RiftPhysicsType, RiftPhysics *);
/* Adds particles (collective; every rank passes the same list; gid = order of addition).
   v and p0 (initial pressure, used by the phase's equation of state) may be NULL. */
PETSC_EXTERN PetscErrorCode RiftAddParticles(Rift, RiftPhase, PetscInt n, const PetscReal x[], const PetscReal v[], const PetscReal p0[]);
/* Adds lattice particles with spacing dp at (lo + (i+1/2) dp) inside the box [lo, hi). */
PETSC_EXTERN PetscErrorCode RiftAddLatticeBox(Rift, RiftPhase, const PetscReal lo[], const PetscReal hi[], PetscInt *nadded);
/* Adds nlayers of wall particles outside the box [lo, hi] on the faces selected by the mask
   (bit 2d: low face of dimension d, bit 2d+1: high face), corners included. */
PETSC_EXTERN PetscErrorCode RiftAddWallLayers(Rift, const PetscReal lo[], const PetscReal hi[], PetscInt nlayers, PetscInt facemask, PetscInt *nadded);
PETSC_EXTERN PetscErrorCode RiftGetNumLayers(Rift, PetscInt *);
/* Periodic directions (per[d] for d < dim): particles leaving one face enter at the other; the
   length must be at least twice the support radius plus skin. */
PETSC_EXTERN PetscErrorCode RiftSetPeriodic(Rift, const PetscBool per[]);
PETSC_EXTERN PetscErrorCode RiftGetPeriodic(Rift, PetscBool per[]);
PETSC_EXTERN PetscErrorCode RiftSetDefaultFinalTime(Rift, PetscReal);
/* A scene's private data and view (called by the scene's set-up function) */
PETSC_EXTERN PetscErrorCode RiftSceneSetContext(Rift rift, void *ctx, PetscErrorCode (*destroy)(void **));
PETSC_EXTERN PetscErrorCode RiftSceneGetContext(Rift rift, void *ctx);
PETSC_EXTERN PetscErrorCode RiftSceneSetView(Rift rift, PetscErrorCode (*view)(Rift, PetscViewer));

/* Water (delta-WCSPH) parameters; defaults the scene sets, options override. */
PETSC_EXTERN PetscErrorCode RiftWaterSetReference(Rift, PetscReal rho0, PetscReal c0);
PETSC_EXTERN PetscErrorCode RiftWaterGetReference(Rift, PetscReal *rho0, PetscReal *c0);
/* The scene's artificial viscosity of water (alpha, beta; default 0.02, 0); -rift_water_alpha|beta override. */
PETSC_EXTERN PetscErrorCode RiftWaterSetViscosity(Rift, PetscReal alpha, PetscReal beta);

/* ---- rock (PHYSICS.md §2-3).  Material of the rock phase; the scene sets defaults, options
   (-rift_rock_E, ...) override.  Angles in degrees; strength_reduction K divides c and R_t. */
typedef struct {
  PetscReal rho0, E, nu;                 /* kg/m^3, Pa, - */
  PetscReal cohesion, tensile, friction; /* c (Pa), R_t (Pa), phi (degrees) */
  PetscReal strength_reduction;          /* K: c -> c/K, R_t -> R_t/K */
} RiftRockMaterial;
PETSC_EXTERN PetscErrorCode RiftRockSetMaterial(Rift, const RiftRockMaterial *);
PETSC_EXTERN PetscErrorCode RiftRockGetMaterial(Rift, RiftRockMaterial *);
/* Failure and cracking on (default) or off (elastic rock); -rift_rock_failure overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetFailure(Rift, PetscBool);
/* The scene's artificial viscosity of rock (Monaghan alpha, beta; default 1, 1); -rift_rock_alpha|beta override. */
PETSC_EXTERN PetscErrorCode RiftRockSetViscosity(Rift, PetscReal alpha, PetscReal beta);
/* The scene's water-DP repulsion strength chi (m^2/s^2; default the water's c0^2); -rift_coupling_chi overrides. */
PETSC_EXTERN PetscErrorCode RiftCouplingSetRepulsion(Rift, PetscReal chi);
/* Broken particles meet the water as moving walls like intact rock (no repulsion); -rift_coupling_broken_wall. */
PETSC_EXTERN PetscErrorCode RiftCouplingSetBrokenAsWall(Rift, PetscBool);
/* The scene's artificial-stress epsilon (default 0.3; 0: off); -rift_rock_artificial_stress overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetArtificialStress(Rift, PetscReal eps);
/* Initial stress of the rock particles (tension positive; 2D xx, yy, xy, zz; 3D xx, yy, zz, xy, xz,
   yz) from a function of position, e.g. geostatic; it sets the density (pressure) and the
   deviatoric stress.  Without it rock starts from the staged pressure p0 and no deviatoric stress. */
PETSC_EXTERN PetscErrorCode RiftRockSetInitialStress(Rift, PetscErrorCode (*fn)(const PetscReal x[], PetscReal sigma[], void *ctx), void *ctx);
/* A pre-existing crack of zero aperture from x0 to x1 (2D; a flaw, a slit): no kernel bond crosses
   it (contact acts across it instead).  With pressure p > 0 (Pa) its faces carry a uniform
   pressure, as of a fluid at p filling it: each rock particle within dp of the cut line (the first
   row on each side) is pushed away from it by p dp.  Call in the scene, any number of times. */
PETSC_EXTERN PetscErrorCode RiftRockAddCut(Rift, const PetscReal x0[], const PetscReal x1[], PetscReal pressure);
/* The pre-cuts: *n of them, cuts[5 k ...] = x0, y0, x1, y1, p (owned by the Rift). */
PETSC_EXTERN PetscErrorCode RiftRockGetCuts(Rift, PetscInt *n, const PetscReal **cuts);
/* The scene's mass-proportional damping of free rock, a -= c v (1/s; default 0): dynamic relaxation
   to a static state.  -rift_rock_damping overrides. */
PETSC_EXTERN PetscErrorCode RiftRockSetDamping(Rift, PetscReal c);
/* Sleeping far-field rock (docs/performance.md; -rift_rock_sleep). */
PETSC_EXTERN PetscErrorCode RiftRockSetSleep(Rift, PetscBool);
PETSC_EXTERN PetscErrorCode RiftRockGetSleepCount(Rift, PetscInt64 *);
/* Body and motion group (RiftSetBody) of each owned particle; -1 for particles that are not rock. */
PETSC_EXTERN PetscErrorCode RiftRockGetBodies(Rift, PetscInt body[], PetscInt group[]);
/* Contact between broken particles and between bodies (PHYSICS.md §3): normal stiffness k_n (Pa/m),
   Coulomb friction angle of the contact (degrees); options -rift_contact_* override. */
PETSC_EXTERN PetscErrorCode RiftContactSetParameters(Rift, PetscReal kn, PetscReal friction_deg);
/* The scene's number of contact-history slots per particle (most contacts one particle can have;
   default 12, e.g. more for a crushed zone); -rift_contact_slots overrides. */
PETSC_EXTERN PetscErrorCode RiftContactSetSlots(Rift, PetscInt nslot);
/* Particles added from now on belong to this body (kernel bonds join particles of one body only;
   different bodies interact by contact) and this motion group: 0 moves freely, g > 0 keeps the
   velocity it was added with (fixed rock: 0; platens) and its reaction force is monitored. */
PETSC_EXTERN PetscErrorCode RiftSetBody(Rift, PetscInt body, PetscInt group);
/* RiftSetBody(rift, RIFT_BODY_DEBRIS, g): particles added from now on are discontinuous from the
   start (debris, rubble: no bond, no stress, contact only); their damage mode is RIFT_ROCK_DEBRIS. */
#define RIFT_BODY_DEBRIS (-1)
/* Force the rest of the scene exerts on the particles of motion group g (> 0), from the last
   right-hand side (collective). */
PETSC_EXTERN PetscErrorCode RiftRockGetReaction(Rift, PetscInt group, PetscReal f[]);
/* Cumulative tensile and shear failures (collective). */
PETSC_EXTERN PetscErrorCode RiftRockGetCrackCounts(Rift, PetscInt64 *tensile, PetscInt64 *shear);
/* Elastic strain energy of intact rock and energy stored in contact springs (collective). */
PETSC_EXTERN PetscErrorCode RiftRockComputeEnergy(Rift, PetscReal *elastic, PetscReal *contact);
/* Cauchy stress (tension positive) of the owned particles: 2D xx, yy, xy, zz; 3D xx, yy, zz, xy,
   xz, yz; zero for non-rock and broken particles.  sigma has nlocal * (2D: 4, 3D: 6) entries. */
PETSC_EXTERN PetscErrorCode RiftRockGetStress(Rift, PetscReal sigma[]);
/* Per owned particle: 0 not rock, 1 intact, 2 broken in tension, 3 broken in shear, 4 debris (broken from the start). */
PETSC_EXTERN PetscErrorCode RiftRockGetDamage(Rift, PetscInt damage[]);
/* Per owned particle: max(sigma1/R_t, Mohr-Coulomb ratio) with the reduced strengths, 1 = failure surface; 0 for
   non-rock and broken particles. */
PETSC_EXTERN PetscErrorCode RiftRockGetFailureIndex(Rift, PetscReal index[]);

/* ---- particle access (owned particles; valid between steps) */
PETSC_EXTERN PetscErrorCode RiftGetLocalSize(Rift, PetscInt *);
PETSC_EXTERN PetscErrorCode RiftGetGlobalSize(Rift, PetscInt *);
PETSC_EXTERN PetscErrorCode RiftGetStateLayout(Rift, PetscInt *bs, PetscInt *xoff, PetscInt *voff, PetscInt *rhooff);
PETSC_EXTERN PetscErrorCode RiftGetState(Rift, const PetscReal **);
PETSC_EXTERN PetscErrorCode RiftRestoreState(Rift, const PetscReal **);
PETSC_EXTERN PetscErrorCode RiftGetPhases(Rift, const PetscInt **);
PETSC_EXTERN PetscErrorCode RiftGetGlobalIds(Rift, const PetscInt64 **);
PETSC_EXTERN PetscErrorCode RiftGetMasses(Rift, const PetscReal **);
PETSC_EXTERN PetscErrorCode RiftGetPressures(Rift, const PetscReal **);
/* The particle store (docs/particles.md): every per-particle field with what it is.  The integrated fields
   are components of the state (RiftGetState, at offset *off of each block); the others are arrays of bs values
   per owned particle in local order (RiftGetField).  Sparse per-pair history (the contact springs) lives in
   pair stores: the entries of owned particle i are [start[i], start[i+1]), each with a partner global id and
   nv values. */
typedef enum {
  RIFT_FIELD_INTEGRATED   = 1 << 0, /* a component of the TS solution (it has a rate) */
  RIFT_FIELD_MIGRATED     = 1 << 1, /* follows its particle through migration and reordering */
  RIFT_FIELD_GHOSTED      = 1 << 2, /* ghost rows carry it (neighbours read it) */
  RIFT_FIELD_CHECKPOINTED = 1 << 3, /* in checkpoints */
  RIFT_FIELD_WRITTEN      = 1 << 4  /* in the HDF5 output */
} RiftFieldFlag;
PETSC_EXTERN PetscErrorCode RiftGetNumFields(Rift, PetscInt *);
PETSC_EXTERN PetscErrorCode RiftGetFieldInfo(Rift, PetscInt k, const char **name, PetscInt *bs, PetscInt *flags, PetscInt *off);
PETSC_EXTERN PetscErrorCode RiftGetField(Rift, const char name[], PetscInt *bs, const PetscReal **values);
PETSC_EXTERN PetscErrorCode RiftGetNumPairStores(Rift, PetscInt *);
PETSC_EXTERN PetscErrorCode RiftGetPairStore(Rift, PetscInt k, const char **name, PetscInt *nv, const PetscInt **start, const PetscInt64 **partner, const PetscReal **values);
/* Shepard-normalised SPH interpolation of the water pressure at a point (collective). */
PETSC_EXTERN PetscErrorCode RiftProbePressure(Rift, const PetscReal x[], PetscReal *p);
/* Kinetic and gravitational energy of all mobile particles (collective). */
PETSC_EXTERN PetscErrorCode RiftComputeEnergy(Rift, PetscReal *kinetic, PetscReal *potential);
/* Largest coordinate of any water particle in each direction (collective). */
PETSC_EXTERN PetscErrorCode RiftComputeWaterExtent(Rift, PetscReal xmax[]);
/* Largest stable time step for the current state (CFL, force and viscous limits; collective). */
PETSC_EXTERN PetscErrorCode RiftComputeStableTimeStep(Rift, PetscReal *);

/* ---- monitors: called after every accepted step (and at the initial state) */
PETSC_EXTERN PetscErrorCode RiftMonitorSet(Rift, PetscErrorCode (*)(Rift, PetscInt, PetscReal, void *), void *, PetscErrorCode (*)(void **));
/* Opens a CSV file on rank 0 that survives crashes line by line. */
PETSC_EXTERN PetscErrorCode RiftCSVOpen(MPI_Comm, const char file[], const char header[], FILE **);

/* ---- output: one HDF5 file per output step plus an XDMF index */
PETSC_EXTERN PetscErrorCode RiftWriteOutput(Rift);

/* ---- checkpoint and restart: every state field, the positions at the last list build, time,
   step, dt and the integrator's rates, so a restart continues bit for bit (-rift_restart file).
   Written to a temporary name and renamed; file NULL: -rift_checkpoint_file. Collective. */
PETSC_EXTERN PetscErrorCode RiftCheckpointWrite(Rift, const char file[]);
/* Ghost particles on this rank and particles that migrations moved so far (all ranks). */
PETSC_EXTERN PetscErrorCode RiftGetGhostCount(Rift, PetscInt *nghost, PetscInt64 *nmoved);
/* max/mean particles per rank after the last redistribution, rebalances and migrations so far. */
PETSC_EXTERN PetscErrorCode RiftGetLoadBalance(Rift, PetscReal *imbalance, PetscInt *nrebalance, PetscInt *nmigrate);

#if defined(__cplusplus)
}
#endif
#endif
