/* The scene-building API a scene's set-up function calls: dimension, domain, spacing, smoothing per phase, periodicity, bodies, gravity, and the particles (lists, lattice boxes, wall layers). */
#include <rift/private/riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <cmath>
#include <algorithm>
#include <cstdio>

static PetscErrorCode RiftCheckDomainBound(Rift);

/**
 * @brief RiftSetDimension - the spatial dimension of the scene, 2 or 3 (default 2).
 *
 * Call it in the scene before the spacing, the domain and the particles: every later array has dim entries per
 * point (2D is plane strain, per unit thickness).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift
 * @param[in] dim  2 or 3
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetDimension(), RiftSetDomain(), RiftSetSpacing()
 */
PetscErrorCode RiftSetDimension(Rift rift, PetscInt dim)
{
  PetscFunctionBegin;
  PetscCheck(dim == 2 || dim == 3, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Dimension %" PetscInt_FMT " is not supported: use 2 or 3", dim);
  PetscCheck(rift->st->staged.empty() && !rift->nstaged_global, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set the dimension before adding particles");
  rift->dim = dim;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetDomain - the box [lo, hi] that holds every particle for the whole run (m).
 *
 * RiftSetUp() stops with an error if a particle of the scene lies outside it, and the run stops if one leaves it
 * through a closed face (the message says which face and why); through an open face (RiftSetFaceOpen()) it is
 * removed and counted.  The cell grid of the neighbour search and the decomposition cover it, so a
 * box much larger than the particles' reach costs memory.  Call it in the scene after RiftSetDimension().
 *
 * @par Logically collective
 * every rank passes the same box.
 *
 * @param[in] rift the Rift
 * @param[in] lo   lower corner, dim entries
 * @param[in] hi   upper corner, dim entries, hi[d] > lo[d]
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetDomain(), RiftSetFaceOpen(), RiftSetPeriodic(), RiftSetDimension()
 */
PetscErrorCode RiftSetDomain(Rift rift, const PetscReal lo[], const PetscReal hi[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) {
    PetscCheck(hi[d] > lo[d], PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "Domain is empty in direction %" PetscInt_FMT ": [%g, %g]; give lo < hi", d, (double)lo[d], (double)hi[d]);
    rift->lo[d] = lo[d];
    rift->hi[d] = hi[d];
  }
  PetscCall(RiftCheckDomainBound(rift));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetDomain - the box [lo, hi] of the scene (m).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] lo   lower corner, dim entries (or NULL)
 * @param[out] hi   upper corner, dim entries (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetDomain()
 */
PetscErrorCode RiftGetDomain(Rift rift, PetscReal lo[], PetscReal hi[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) {
    if (lo) lo[d] = rift->lo[d];
    if (hi) hi[d] = rift->hi[d];
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetSpacing - the scene's particle spacing dp (m) and smoothing length over spacing h/dp.
 *
 * It sets the smoothing length of each phase (h_phase = h/dp of the phase times dp: RiftSetPhaseSmoothing() gives a
 * phase its own, walls take the water's), h = the largest of them, the support radius and the number of wall layers
 * (RiftGetNumLayers()).  The options -rift_dp and -rift_h_over_dp, when given, replace the values passed here, so a
 * scene sizes its geometry from RiftGetSpacing() after this call.  Call it before adding particles; h/dp must lie in
 * [0.5, 4].
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift the Rift
 * @param[in] dp   the particle spacing (m), positive
 * @param[in] hfac h/dp, in [0.5, 4]
 *
 * @par Options Database Keys
 * - `-rift_dp <dp>` - overrides dp
 * - `-rift_h_over_dp <h/dp>` - overrides h/dp of every phase
 * - `-rift_h_over_dp_water <h/dp>`, `-rift_h_over_dp_rock <h/dp>` - override the h/dp of one phase
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetSpacing(), RiftSetPhaseSmoothing(), RiftGetNumLayers(), RiftSetKernelType()
 */
PetscErrorCode RiftSetSpacing(Rift rift, PetscReal dp, PetscReal hfac)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  if (rift->user_dp > 0) dp = rift->user_dp;
  if (rift->user_hfac > 0) hfac = rift->user_hfac;
  PetscCheck(dp > 0 && std::isfinite(dp), comm, PETSC_ERR_ARG_OUTOFRANGE, "Particle spacing dp = %g must be positive (-rift_dp or the scene's resolution option)", (double)dp);
  PetscCheck(hfac > 0 && std::isfinite(hfac), comm, PETSC_ERR_ARG_OUTOFRANGE, "Smoothing length h = %g dp must be positive (-rift_h_over_dp)", (double)hfac);
  PetscCheck(hfac >= 0.5 && hfac <= 4, comm, PETSC_ERR_ARG_OUTOFRANGE, "h/dp = %g is outside [0.5, 4]: a kernel support must hold neighbours but not the whole domain", (double)hfac);
  PetscCheck(rift->st->staged.empty() && !rift->nstaged_global, comm, PETSC_ERR_ORDER, "Set the spacing before adding particles");
  rift->dp   = dp;
  rift->hfac = hfac;
  rift->h    = 0;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
    const PetscInt q = p == RIFT_PHASE_WALL ? RIFT_PHASE_WATER : p; /* walls bound the water: its h */
    /* the user's per-phase option, else the user's -rift_h_over_dp, else the scene's per-phase value, else hfac */
    const PetscReal f = rift->user_hphfac[q] > 0 ? rift->user_hphfac[q] : (rift->user_hfac > 0 || rift->hphfac[q] <= 0 ? hfac : rift->hphfac[q]);
    PetscCheck(f >= 0.5 && f <= 4, comm, PETSC_ERR_ARG_OUTOFRANGE, "h/dp = %g of the %s phase is outside [0.5, 4] (-rift_h_over_dp_water|rock)", (double)f, q == RIFT_PHASE_WATER ? "water" : "rock");
    rift->hph[p] = f * dp;
    rift->h      = PetscMax(rift->h, rift->hph[p]);
  }
  rift->rc      = rift->kernel.f.support * rift->h;
  rift->nlayers = (PetscInt)std::ceil(rift->rc / dp - 1e-9);
  PetscCall(RiftCheckDomainBound(rift));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetPhaseSmoothing - the scene's h/dp of one phase, water or rock (walls take the water's).
 *
 * A pair of particles of two phases uses the larger h of the two.  The paper's karst tunnel uses h = dp for the rock
 * and 1.5 dp for the water.  Call it after RiftSetSpacing() and before adding particles; 0 restores the spacing's h/dp.
 * -rift_h_over_dp_water|rock override it, and -rift_h_over_dp sets every phase alike.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift  the Rift
 * @param[in] phase RIFT_PHASE_WATER or RIFT_PHASE_ROCK
 * @param[in] hfac  its h/dp, in [0.5, 4]; 0: the spacing's
 *
 * @par Options Database Keys
 * - `-rift_h_over_dp_water <h/dp>` - the water's (and the walls'), overrides this
 * - `-rift_h_over_dp_rock <h/dp>` - the rock's, overrides this
 * - `-rift_h_over_dp <h/dp>` - every phase's, unless its own option is given
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetPhaseSmoothing(), RiftSetSpacing()
 */
PetscErrorCode RiftSetPhaseSmoothing(Rift rift, RiftPhase phase, PetscReal hfac)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCheck(phase == RIFT_PHASE_WATER || phase == RIFT_PHASE_ROCK, comm, PETSC_ERR_ARG_OUTOFRANGE, "RiftSetPhaseSmoothing: the phase must be water or rock (walls take the water's h)");
  PetscCheck(hfac >= 0 && std::isfinite(hfac), comm, PETSC_ERR_ARG_OUTOFRANGE, "RiftSetPhaseSmoothing: h/dp %g must be non-negative (0: the spacing's)", (double)hfac);
  PetscCheck(rift->dp > 0, comm, PETSC_ERR_ORDER, "Call RiftSetSpacing before RiftSetPhaseSmoothing");
  rift->hphfac[phase] = hfac;
  PetscCall(RiftSetSpacing(rift, rift->dp, rift->hfac));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetSpacing - the particle spacing dp and the smoothing length h, the largest of the phases' (m).
 *
 * After RiftSetSpacing() these are the values in effect: -rift_dp and -rift_h_over_dp applied.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] dp   the spacing (or NULL)
 * @param[out] h    the largest smoothing length of the phases (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_dp <dp>`, `-rift_h_over_dp <h/dp>` - see RiftSetSpacing()
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetSpacing(), RiftGetPhaseSmoothing()
 */
PetscErrorCode RiftGetSpacing(Rift rift, PetscReal *dp, PetscReal *h)
{
  PetscFunctionBegin;
  if (dp) *dp = rift->dp;
  if (h) *h = rift->h;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPhaseSmoothing - the smoothing length over the spacing, h/dp, of one phase.
 *
 * Call it after RiftSetSpacing() (in the scene) or after RiftSetUp().
 *
 * @par Not collective
 *
 * @param[in]  rift      the Rift
 * @param[in]  phase     RIFT_PHASE_WATER, RIFT_PHASE_WALL (the water's) or RIFT_PHASE_ROCK
 * @param[out] h_over_dp its h/dp
 *
 * @par Options Database Keys
 * - `-rift_h_over_dp_water <h/dp>`, `-rift_h_over_dp_rock <h/dp>` - see RiftSetPhaseSmoothing()
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetPhaseSmoothing(), RiftGetSpacing()
 */
PetscErrorCode RiftGetPhaseSmoothing(Rift rift, RiftPhase phase, PetscReal *h_over_dp)
{
  PetscFunctionBegin;
  PetscCheck(phase >= 0 && phase < RIFT_NUM_PHASES, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Unknown phase %d", (int)phase);
  PetscCheck(rift->dp > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "The spacing is set by the scene: call RiftGetPhaseSmoothing after RiftSetUp");
  *h_over_dp = rift->hph[phase] / rift->dp;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetNumLayers - the number of wall layers that cover the kernel support, ceil(support radius / dp).
 *
 * Valid after RiftSetSpacing(); scenes pass it to RiftAddWallLayers() and size margins with it.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] n    the number of layers
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddWallLayers(), RiftSetSpacing()
 */
PetscErrorCode RiftGetNumLayers(Rift rift, PetscInt *n)
{
  PetscFunctionBegin;
  *n = rift->nlayers;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetPeriodic - the periodic directions of the domain: a particle leaving one face enters at the other.
 *
 * RiftSetUp() checks that each periodic length is at least 2 (r_c + skin dp), r_c the support radius and skin the
 * largest Verlet skin (a particle must not meet its own image).  Call it in the scene before RiftSetUp() completes.
 *
 * @par Logically collective
 * every rank passes the same flags.
 *
 * @param[in] rift the Rift
 * @param[in] per  per[d] for d < dim: whether direction d is periodic
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetPeriodic(), RiftSetDomain()
 */
PetscErrorCode RiftSetPeriodic(Rift rift, const PetscBool per[])
{
  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set periodic directions before RiftSetUp() completes");
  for (PetscInt d = 0; d < RIFT_MAX_DIM; d++) rift->periodic[d] = d < rift->dim ? per[d] : PETSC_FALSE;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPeriodic - the periodic directions of the domain.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] per  per[d] for d < dim
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetPeriodic()
 */
PetscErrorCode RiftGetPeriodic(Rift rift, PetscBool per[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) per[d] = rift->periodic[d];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetBody - the body and the motion group of the particles added from now on.
 *
 * Both matter for rock.  Kernel bonds join rock particles of one body only; different bodies interact by contact
 * (RIFTPHYSICSCONTACT).  Motion group 0 moves freely; a rock particle of a group g > 0 keeps the velocity it was added
 * with (0: fixed rock; a platen moving at a prescribed speed), still carries stress, never fails, and the force the
 * rest of the scene exerts on the group is its reaction (RiftRockGetReaction()).  body RIFT_BODY_DEBRIS makes the particles discontinuous from the start
 * (rubble: no bond, contact only).  The scene's calls end with the scene: RiftSetUp() resets body and group to 0.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift  the Rift
 * @param[in] body  the body, >= 0, or RIFT_BODY_DEBRIS
 * @param[in] group the motion group, in [0, 8)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddParticles(), RiftRockGetReaction(), RiftRockGetBodies(), RiftContactSetParameters()
 */
PetscErrorCode RiftSetBody(Rift rift, PetscInt body, PetscInt group)
{
  PetscFunctionBegin;
  PetscCheck(body >= 0 || body == RIFT_BODY_DEBRIS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Body %" PetscInt_FMT " must be non-negative, or RIFT_BODY_DEBRIS for particles broken from the start", body);
  PetscCheck(group >= 0 && group < RIFT_MAX_GROUPS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Motion group %" PetscInt_FMT " must lie in [0, %d)", group, RIFT_MAX_GROUPS);
  rift->curbody  = body;
  rift->curgroup = group;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetGravity - the scene's gravity vector (m/s^2), applied to every mobile particle by the gravity module
 * (RIFTPHYSICSGRAVITY).
 *
 * The gravity module's -rift_gravity, read in RiftSetUp() after the scene, overrides it.  A gravity function
 * (RiftSetGravityFunction()) replaces it at every right-hand side.
 *
 * @par Logically collective
 * every rank passes the same vector.
 *
 * @param[in] rift the Rift
 * @param[in] g    gravity, dim entries
 *
 * @par Options Database Keys
 * - `-rift_gravity <gx,gy[,gz]>` - overrides it (with the gravity module)
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetGravity(), RiftSetGravityFunction(), RiftAddPhysics()
 */
PetscErrorCode RiftSetGravity(Rift rift, const PetscReal g[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) rift->g[d] = g[d];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetGravityFunction - a time-dependent gravity g = fn(t), evaluated at every right-hand side (loading
 * ramps, tilting; a restart sees the same g(t)).
 *
 * fn is called at once with t = 0 to set g.  It overrides -rift_gravity and RiftSetGravity() at every evaluation; NULL
 * returns to a constant gravity, the last one set.  A previous context is destroyed.
 *
 * @par Logically collective
 * every rank passes the same function.
 *
 * @param[in] rift    the Rift
 * @param[in] fn      fn(t, g, ctx) sets g[0..dim-1] (m/s^2) at the time t (s); or NULL
 * @param[in] ctx     its context
 * @param[in] destroy frees ctx in RiftDestroy() or at the next call (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetGravity(), RiftGetGravity()
 */
PetscErrorCode RiftSetGravityFunction(Rift rift, PetscErrorCode (*fn)(PetscReal, PetscReal[], void *), void *ctx, PetscErrorCode (*destroy)(void **))
{
  PetscFunctionBegin;
  if (rift->gdestroy) PetscCall((*rift->gdestroy)(&rift->gctx));
  rift->gfun     = fn;
  rift->gctx     = ctx;
  rift->gdestroy = destroy;
  if (fn) PetscCall((*fn)(0.0, rift->g, ctx));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetGravity - the gravity vector (m/s^2): the scene's or -rift_gravity, or with a gravity function its
 * value at the last right-hand side.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] g    gravity, dim entries
 *
 * @par Options Database Keys
 * - `-rift_gravity <gx,gy[,gz]>` - see RiftSetGravity()
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetGravity(), RiftSetGravityFunction()
 */
PetscErrorCode RiftGetGravity(Rift rift, PetscReal g[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) g[d] = rift->g[d];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftAddParticles - stages n particles of one phase, with the current body and motion group (RiftSetBody()).
 *
 * Every rank passes the same list.  Global ids follow the order of addition (the first particle of the scene is 0),
 * so they do not depend on the number of ranks; each rank keeps a contiguous share until the first migration.  The
 * particles become the state in RiftSetUp(): masses rho0 dp^dim of their phase (per unit thickness in 2D), initial
 * density from p0 through the phase's equation of state.  Call it in the scene, after RiftSetSpacing().
 *
 * @par Collective
 * on the Rift's communicator: every rank calls it with the same list.
 *
 * @param[in] rift  the Rift, before RiftSetUp() completes
 * @param[in] phase the phase of the particles
 * @param[in] n     the number of particles
 * @param[in] x     their positions, n * dim values (m)
 * @param[in] v     their velocities, n * dim values (m/s), or NULL for rest; ignored for walls
 * @param[in] p0    their initial pressures (Pa), or NULL for 0
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddLatticeBox(), RiftAddWallLayers(), RiftSetBody(), RiftSceneRegister()
 */
PetscErrorCode RiftAddParticles(Rift rift, RiftPhase phase, PetscInt n, const PetscReal x[], const PetscReal v[], const PetscReal p0[])
{
  PetscMPIInt rank, size;
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, comm, PETSC_ERR_ORDER, "Particles are added by the scene, before RiftSetUp() completes");
  PetscCheck(phase >= 0 && phase < RIFT_NUM_PHASES, comm, PETSC_ERR_ARG_OUTOFRANGE, "Unknown phase %d", (int)phase);
  PetscCheck(rift->dp > 0, comm, PETSC_ERR_ORDER, "Call RiftSetSpacing() before adding particles");
  PetscCall(RiftCheckParticleBudget(rift, (PetscReal)n, "RiftAddParticles()"));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const PetscInt64 start = (PetscInt64)n * rank / size, end = (PetscInt64)n * (rank + 1) / size;
  for (PetscInt64 i = start; i < end; i++) {
    RiftStagedParticle s;
    PetscCall(PetscMemzero(&s, sizeof(s)));
    s.gid   = rift->nstaged_global + i;
    s.phase = phase;
    for (PetscInt d = 0; d < rift->dim; d++) {
      s.x[d] = x[i * rift->dim + d];
      s.v[d] = v ? v[i * rift->dim + d] : 0.0;
    }
    s.p0    = p0 ? p0[i] : 0.0;
    s.body  = rift->curbody;
    s.group = rift->curgroup;
    rift->st->staged.push_back(s);
  }
  rift->nstaged_global += n;
  if (n) rift->hasphase[phase] = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* lattice indices covering [lo, hi) with points at lo + (i + 1/2) dp */
static PetscReal LatticeCountReal(PetscReal lo, PetscReal hi, PetscReal dp)
{
  return PetscMax(0, std::floor((hi - lo) / dp + 1e-9));
}
static PetscInt LatticeCount(PetscReal lo, PetscReal hi, PetscReal dp)
{
  return (PetscInt)LatticeCountReal(lo, hi, dp);
}

/* the memory a new particle needs, at most, from staging to the first step: the tunnel's measured 852 B (-rift_view,
   docs/particles.md) plus the staged copy */
#define RIFT_BYTES_PER_PARTICLE 1024.0

/* rift->memavail: rank 0's MemAvailable in bytes (-1: unknown), read once (collective on the first call) */
static PetscErrorCode RiftMemoryAvailable(Rift rift)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt rank;
  double      avail = -1;

  PetscFunctionBegin;
  if (rift->memavail != 0) PetscFunctionReturn(0);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    FILE *fp = fopen("/proc/meminfo", "r");
    char  line[256];
    while (fp && fgets(line, sizeof(line), fp)) {
      double kb;
      if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1) avail = 1024.0 * kb;
    }
    if (fp) fclose(fp);
  }
  PetscCallMPI(MPI_Bcast(&avail, 1, MPI_DOUBLE, 0, comm));
  rift->memavail = avail;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftCheckParticleBudget - refuses, before anything is allocated, a scene that would make more particles than
 * the memory available can hold (a mistyped resolution such as -rift_dp 1e-7 or -rift_tank_nh 100000).
 *
 * RiftAddParticles(), RiftAddLatticeBox() and RiftAddWallLayers() call it with their exact counts; a scene that
 * builds its own lattice calls it with the count of its loop before it starts.  The bound is about 1 kB per particle
 * (the karst tunnel's measured 852 B plus the staged copy) against the memory the system reports available
 * (MemAvailable of /proc/meminfo on rank 0; without it only the index range is checked).
 *
 * @par Collective
 * on the Rift's communicator: every rank passes the same count.
 *
 * @param[in] rift the Rift, in its scene
 * @param[in] n    the particles about to be added (a real number: it may be far beyond any integer type)
 * @param[in] what what adds them, for the message (e.g. "the rock lattice")
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftAddParticles(), RiftAddLatticeBox()
 */
PetscErrorCode RiftCheckParticleBudget(Rift rift, PetscReal n, const char what[])
{
  MPI_Comm        comm  = PetscObjectComm((PetscObject)rift);
  const PetscReal total = (PetscReal)rift->nstaged_global + n;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(RiftMemoryAvailable(rift));
  PetscCheck(std::isfinite(n) && n >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Scene '%s': %s would add %g particles: check the geometry and the spacing options", rift->scenetype, what, (double)n);
  PetscCheck(n < (PetscReal)PETSC_MAX_INT && total < 9.2e18, comm, PETSC_ERR_ARG_OUTOFRANGE, "Scene '%s': %s would add %.4g particles at dp = %g, more than a PetscInt can count (%d): coarsen the resolution (a larger -rift_dp or the scene's particle counts)", rift->scenetype, what, (double)n, (double)rift->dp, (int)PETSC_MAX_INT);
  PetscCheck(rift->memavail < 0 || total * RIFT_BYTES_PER_PARTICLE <= rift->memavail, comm, PETSC_ERR_ARG_OUTOFRANGE, "Scene '%s' would make %.4g particles (%s adds %.4g at dp = %g), about %.3g GB at about 1 kB per particle, more than the %.3g GB of memory available now: coarsen the resolution (a larger -rift_dp, or smaller particle counts of the scene's options)", rift->scenetype, (double)total, what, (double)n, (double)rift->dp, (double)(total * RIFT_BYTES_PER_PARTICLE / 1e9), (double)(rift->memavail / 1e9));
  PetscFunctionReturn(0);
}

/* Once the domain and dp are both known: the domain holds at most prod (hi - lo)/dp particles at spacing dp.  A
   scene that builds its own lattice loops over about as many sites, so a bound far beyond the memory (eight times:
   a domain may be mostly empty) is refused here, before any loop runs; the exact counts are checked as the
   particles are added (RiftCheckParticleBudget). */
static PetscErrorCode RiftCheckDomainBound(Rift rift)
{
  PetscReal bound = 1;
  PetscBool known = (PetscBool)(rift->dp > 0 && rift->dim > 0);

  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim && known; d++) {
    if (!(rift->hi[d] > rift->lo[d])) known = PETSC_FALSE;
    else bound *= (rift->hi[d] - rift->lo[d]) / rift->dp;
  }
  if (!known) PetscFunctionReturn(0);
  PetscCall(RiftMemoryAvailable(rift));
  PetscCheck(bound < 8.0 * (PetscReal)PETSC_MAX_INT && (rift->memavail < 0 || bound * RIFT_BYTES_PER_PARTICLE <= 8 * rift->memavail), PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Scene '%s': its domain holds up to %.4g particles at dp = %g (about %.3g GB at about 1 kB per particle), far more than the %.3g GB of memory available now: coarsen the resolution (a larger -rift_dp, or smaller particle counts of the scene's options)", rift->scenetype, (double)bound, (double)rift->dp, (double)(bound * RIFT_BYTES_PER_PARTICLE / 1e9), (double)(rift->memavail / 1e9));
  PetscFunctionReturn(0);
}


/**
 * @brief RiftAddLatticeBox - adds the particles of a square (cubic) lattice of spacing dp at lo + (i + 1/2) dp inside
 * the box [lo, hi).
 *
 * @par Collective
 * on the Rift's communicator: every rank passes the same box.
 *
 * @param[in]  rift   the Rift, before RiftSetUp() completes, after RiftSetSpacing()
 * @param[in]  phase  the phase of the particles
 * @param[in]  lo     lower corner, dim entries (m)
 * @param[in]  hi     upper corner, dim entries (m)
 * @param[out] nadded the number of particles added (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddParticles(), RiftAddWallLayers()
 */
PetscErrorCode RiftAddLatticeBox(Rift rift, RiftPhase phase, const PetscReal lo[], const PetscReal hi[], PetscInt *nadded)
{
  PetscInt               n[3] = {1, 1, 1};
  std::vector<PetscReal> x;
  const PetscInt         dim = rift->dim;

  PetscFunctionBegin;
  PetscCheck(rift->dp > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Call RiftSetSpacing() before adding particles");
  {
    PetscReal nn = 1;
    for (PetscInt d = 0; d < dim; d++) nn *= LatticeCountReal(lo[d], hi[d], rift->dp);
    PetscCall(RiftCheckParticleBudget(rift, nn, "a lattice box"));
  }
  for (PetscInt d = 0; d < dim; d++) n[d] = PetscMax(0, LatticeCount(lo[d], hi[d], rift->dp));
  x.reserve((size_t)n[0] * n[1] * n[2] * dim);
  for (PetscInt k = 0; k < n[2]; k++)
    for (PetscInt j = 0; j < n[1]; j++)
      for (PetscInt i = 0; i < n[0]; i++) {
        const PetscInt ijk[3] = {i, j, k};
        for (PetscInt d = 0; d < dim; d++) x.push_back(lo[d] + (ijk[d] + 0.5) * rift->dp);
      }
  const PetscInt np = (PetscInt)(x.size() / dim);
  PetscCall(RiftAddParticles(rift, phase, np, x.data(), NULL, NULL));
  if (nadded) *nadded = np;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftAddWallLayers - adds nl layers of wall particles (RIFT_PHASE_WALL) outside the box [lo, hi] on the faces
 * the mask selects, corners included, on the lattice of the box.
 *
 * @par Collective
 * on the Rift's communicator: every rank passes the same values.
 *
 * @param[in]  rift   the Rift, before RiftSetUp() completes, after RiftSetSpacing()
 * @param[in]  lo     lower corner of the box the walls enclose, dim entries (m)
 * @param[in]  hi     upper corner, dim entries (m)
 * @param[in]  nl     the number of layers, positive (RiftGetNumLayers() covers the kernel support)
 * @param[in]  mask   the faces: bit 2d the low face of direction d, bit 2d+1 the high face (1 | 2 | 4: left, right and
 *                    bottom in 2D)
 * @param[out] nadded the number of particles added (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetNumLayers(), RiftAddLatticeBox(), RiftAddParticles()
 */
PetscErrorCode RiftAddWallLayers(Rift rift, const PetscReal lo[], const PetscReal hi[], PetscInt nl, PetscInt mask, PetscInt *nadded)
{
  PetscInt               n[3] = {1, 1, 1}, a[3] = {0, 0, 0}, b[3] = {1, 1, 1};
  std::vector<PetscReal> x;
  const PetscInt         dim = rift->dim;

  PetscFunctionBegin;
  PetscCheck(rift->dp > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Call RiftSetSpacing() before adding particles");
  PetscCheck(nl > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Number of wall layers %" PetscInt_FMT " must be positive", nl);
  { /* the layers: the box with its layers less the box (an upper bound when not every face has walls) */
    PetscReal outer = 1, inner = 1;
    for (PetscInt d = 0; d < dim; d++) {
      const PetscReal c = LatticeCountReal(lo[d], hi[d], rift->dp);
      outer *= c + 2 * nl, inner *= c;
    }
    PetscCall(RiftCheckParticleBudget(rift, outer - inner, "the wall layers"));
  }
  for (PetscInt d = 0; d < dim; d++) {
    n[d] = LatticeCount(lo[d], hi[d], rift->dp);
    a[d] = (mask & (1 << (2 * d))) ? -nl : 0;
    b[d] = (mask & (1 << (2 * d + 1))) ? n[d] + nl : n[d];
  }
  for (PetscInt k = a[2]; k < b[2]; k++)
    for (PetscInt j = a[1]; j < b[1]; j++)
      for (PetscInt i = a[0]; i < b[0]; i++) {
        const PetscInt ijk[3] = {i, j, k};
        PetscBool      inside = PETSC_TRUE;
        for (PetscInt d = 0; d < dim; d++)
          if (ijk[d] < 0 || ijk[d] >= n[d]) inside = PETSC_FALSE;
        if (inside) continue;
        for (PetscInt d = 0; d < dim; d++) x.push_back(lo[d] + (ijk[d] + 0.5) * rift->dp);
      }
  const PetscInt np = (PetscInt)(x.size() / dim);
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_WALL, np, x.data(), NULL, NULL));
  if (nadded) *nadded = np;
  for (PetscInt f = 0; f < 2 * dim; f++) { /* the slabs, for the leak check at every rebuild (RiftWallLeakCheck_Private) */
    if (!(mask & (1 << f))) continue;
    const PetscInt d = f / 2;
    PetscReal      s[RIFT_SLAB] = {(PetscReal)f, f % 2 ? lo[d] + n[d] * rift->dp : lo[d], nl * rift->dp, 0, 0, 0, 0, 0, 0, (PetscReal)mask};
    for (PetscInt e = 0; e < dim; e++) s[3 + e] = lo[e], s[6 + e] = lo[e] + n[e] * rift->dp;
    rift->st->slabs.insert(rift->st->slabs.end(), s, s + RIFT_SLAB);
  }
  PetscFunctionReturn(0);
}
