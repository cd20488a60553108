/* Scene building (staged particles), the DMSwarm, the packed state and particle access. */
#include <riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <cmath>
#include <algorithm>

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
 * (a leaking wall, a too large step).  The cell grid of the neighbour search and the decomposition cover it, so a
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
 * @see RiftGetDomain(), RiftSetPeriodic(), RiftSetDimension()
 */
PetscErrorCode RiftSetDomain(Rift rift, const PetscReal lo[], const PetscReal hi[])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) {
    PetscCheck(hi[d] > lo[d], PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "Domain is empty in direction %" PetscInt_FMT ": [%g, %g]; give lo < hi", d, (double)lo[d], (double)hi[d]);
    rift->lo[d] = lo[d];
    rift->hi[d] = hi[d];
  }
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
 * @brief RiftGetGhostCount - the ghost particles of this rank and the particles that migrations moved so far (summed
 * over the ranks).
 *
 * @par Not collective
 *
 * @param[in]  rift  the Rift
 * @param[out] ng    ghost particles on this rank (or NULL)
 * @param[out] moved particles moved between ranks by all migrations so far, all ranks (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftGetLoadBalance(), RiftView()
 */
PetscErrorCode RiftGetGhostCount(Rift rift, PetscInt *ng, PetscInt64 *moved)
{
  PetscFunctionBegin;
  if (ng) *ng = rift->nghost;
  if (moved) *moved = rift->nmoved;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetLoadBalance - how well the particles are spread over the ranks.
 *
 * The imbalance is the largest over the mean work per rank (phase-weighted particles) after the last
 * redistribution; 1 on one rank.
 *
 * @par Not collective
 *
 * @param[in]  rift       the Rift
 * @param[out] imbalance  max/mean work per rank (or NULL)
 * @param[out] nrebalance the bisections recomputed after the first (or NULL)
 * @param[out] nmigrate   the migrations so far (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_partition <rcb>` - the decomposition
 * - `-rift_balance_threshold <1.2>` - the imbalance above which the bisection is recomputed at a list rebuild
 *
 * @par Level
 * advanced
 *
 * @see RiftGetGhostCount(), RiftView()
 */
PetscErrorCode RiftGetLoadBalance(Rift rift, PetscReal *imbalance, PetscInt *nrebalance, PetscInt *nmigrate)
{
  PetscFunctionBegin;
  if (imbalance) *imbalance = rift->imbalance;
  if (nrebalance) *nrebalance = rift->nrebalance;
  if (nmigrate) *nmigrate = rift->nmigrate;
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
 * @brief RiftAddPhysics - switches a physics module on: only the modules a scene adds run and own fields.
 *
 * Scenes call it; adding a module twice is harmless.  RiftSetUp() adds the coupling module (RIFTPHYSICSCOUPLING) when
 * the scene has both water and rock.  At most 16 modules.
 *
 * @par Collective
 * on the Rift's communicator: it creates the module.
 *
 * @param[in] rift the Rift, before RiftSetUp() completes
 * @param[in] type RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSGRAVITY, RIFTPHYSICSROCK, RIFTPHYSICSCONTACT,
 *                 RIFTPHYSICSCOUPLING or a type registered with RiftPhysicsRegister()
 *
 * @par Options Database Keys
 * none (each module reads its own in RiftSetUp())
 *
 * @par Level
 * intermediate
 *
 * @see RiftHasPhysics(), RiftGetPhysics(), RiftPhysicsRegister()
 */
PetscErrorCode RiftAddPhysics(Rift rift, RiftPhysicsType type)
{
  RiftPhysics p;
  PetscBool   has;

  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Physics modules are chosen before RiftSetUp() completes");
  PetscCall(RiftHasPhysics(rift, type, &has));
  if (has) PetscFunctionReturn(0);
  PetscCheck(rift->nphys < RIFT_MAX_PHYSICS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "At most %d physics modules", RIFT_MAX_PHYSICS);
  PetscCall(RiftPhysicsCreate_Private(rift, type, &p));
  rift->phys[rift->nphys++] = p;
  { /* water and rock together: the fluid-solid coupling (docs/physics.md §5), and only then; added with the second of
       the two, so that the scene can set it up (RiftCouplingSetRepulsion() &c.) */
    PetscBool w, r, c;
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &w));
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSROCK, &r));
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSCOUPLING, &c));
    if (w && r && !c) PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCOUPLING));
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftHasPhysics - whether the scene switched a physics module on.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  type the module's type
 * @param[out] has  PETSC_TRUE when it is on
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddPhysics(), RiftGetPhysics()
 */
PetscErrorCode RiftHasPhysics(Rift rift, RiftPhysicsType type, PetscBool *has)
{
  PetscFunctionBegin;
  *has = PETSC_FALSE;
  for (PetscInt k = 0; k < rift->nphys; k++) {
    PetscBool same;
    PetscCall(PetscObjectTypeCompare((PetscObject)rift->phys[k], type, &same));
    if (same) *has = PETSC_TRUE;
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPhysics - the physics module of a type, or NULL when it is not on.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  type the module's type
 * @param[out] p    the module, or NULL
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftAddPhysics(), RiftHasPhysics()
 */
PetscErrorCode RiftGetPhysics(Rift rift, RiftPhysicsType type, RiftPhysics *p)
{
  PetscFunctionBegin;
  *p = NULL;
  for (PetscInt k = 0; k < rift->nphys; k++) {
    PetscBool same;
    PetscCall(PetscObjectTypeCompare((PetscObject)rift->phys[k], type, &same));
    if (same) *p = rift->phys[k];
  }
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
static PetscInt LatticeCount(PetscReal lo, PetscReal hi, PetscReal dp)
{
  return (PetscInt)std::floor((hi - lo) / dp + 1e-9);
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
  PetscFunctionReturn(0);
}

/* Stops every rank with the same message about the first (lowest gid) offending particle.
   bad: this rank's offending local index or -1. */
PetscErrorCode RiftParticleError(Rift rift, PetscInt bad, const PetscReal *x, PetscErrorCode code, const char what[], PetscInt step)
{
  MPI_Comm   comm = PetscObjectComm((PetscObject)rift);
  PetscInt64 g    = bad >= 0 ? rift->st->gid[bad] : INT64_MAX, gmin;
  PetscReal  pos[4] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL}, gpos[4];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Allreduce(&g, &gmin, 1, MPIU_INT64, MPI_MIN, comm));
  if (gmin == INT64_MAX) PetscFunctionReturn(0);
  if (bad >= 0 && g == gmin) {
    for (PetscInt d = 0; d < rift->dim; d++) pos[d] = x[d];
    pos[3] = rift->st->phase[bad];
  }
  PetscCallMPI(MPI_Allreduce(pos, gpos, 4, MPIU_REAL, MPI_MAX, comm));
  if (rift->dim == 3) SETERRQ(comm, code, "Particle %" PetscInt64_FMT " (%s) at (%g, %g, %g) %s at step %" PetscInt_FMT, gmin, RiftPhases[(int)gpos[3]], (double)gpos[0], (double)gpos[1], (double)gpos[2], what, step);
  SETERRQ(comm, code, "Particle %" PetscInt64_FMT " (%s) at (%g, %g) %s at step %" PetscInt_FMT, gmin, RiftPhases[(int)gpos[3]], (double)gpos[0], (double)gpos[1], what, step);
}

PetscErrorCode RiftParticlesSetUp(Rift rift)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  const PetscInt dim  = rift->dim;
  RiftStore     *st   = rift->st;
  PetscInt       nl   = (PetscInt)st->staged.size();
  PetscInt       ncell[3] = {1, 1, 1};

  PetscFunctionBegin;
  /* geometry must lie inside the domain */
  {
    PetscInt bad = -1;
    for (PetscInt i = 0; i < nl && bad < 0; i++)
      for (PetscInt d = 0; d < dim; d++)
        if (!(st->staged[i].x[d] >= rift->lo[d] && st->staged[i].x[d] <= rift->hi[d])) bad = i;
    st->gid.resize(nl);
    st->phase.resize(nl);
    for (PetscInt i = 0; i < nl; i++) {
      st->gid[i]   = st->staged[i].gid;
      st->phase[i] = st->staged[i].phase;
    }
    char msg[512];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "lies outside the domain [%g, %g] x [%g, %g]%s: the scene's geometry does not fit; enlarge the domain or shrink the geometry", (double)rift->lo[0], (double)rift->hi[0], (double)rift->lo[1], (double)rift->hi[1], dim == 3 ? " x [...]" : ""));
    PetscCall(RiftParticleError(rift, bad, bad >= 0 ? st->staged[bad].x : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, 0));
  }

  /* cell DM: a uniform vertex DMDA with cells of one support radius */
  for (PetscInt d = 0; d < dim; d++) ncell[d] = PetscMax(1, (PetscInt)std::ceil((rift->hi[d] - rift->lo[d]) / rift->rc));
  if (dim == 2) {
    PetscCall(DMDACreate2d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, ncell[0] + 1, ncell[1] + 1, PETSC_DECIDE, PETSC_DECIDE, 1, 1, NULL, NULL, &rift->celldm));
  } else {
    PetscCall(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, ncell[0] + 1, ncell[1] + 1, ncell[2] + 1, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, 1, NULL, NULL, NULL, &rift->celldm));
  }
  PetscCall(DMSetUp(rift->celldm));
  PetscCall(DMDASetUniformCoordinates(rift->celldm, rift->lo[0], rift->hi[0], rift->lo[1], rift->hi[1], dim == 3 ? rift->lo[2] : 0, dim == 3 ? rift->hi[2] : 0));

  /* the swarm: only the fields of the active modules (state components other than position) */
  PetscCall(DMCreate(comm, &rift->swarm));
  PetscCall(PetscObjectSetName((PetscObject)rift->swarm, "rift_particles"));
  PetscCall(DMSetType(rift->swarm, DMSWARM));
  PetscCall(DMSetDimension(rift->swarm, dim));
  PetscCall(DMSwarmSetType(rift->swarm, DMSWARM_PIC));
  PetscCall(DMSwarmSetCellDM(rift->swarm, rift->celldm));
  PetscCall(DMSwarmInitializeFieldRegister(rift->swarm));
  PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "phase", 1, PETSC_INT));
  PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "mass", 1, PETSC_REAL));
  for (PetscInt f = 0; f < rift->nfield; f++) { /* what a migration carries: the integrated and the migrated fields */
    const RiftField *fd = &rift->field[f];
    if (fd->off == rift->xoff || !(fd->flags & RIFT_FIELD_MIGRATED)) continue; /* positions live in DMSwarmPIC_coor */
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, fd->name, fd->bs, PETSC_REAL));
  }
  {
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(comm, &size));
    rift->migrate_fields = (PetscBool)(size > 1);
  }
  if (rift->migrate_fields) { /* what a migration carries besides: positions at build, integrator rates */
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_xref", dim, PETSC_REAL));
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_rates", rift->bs, PETSC_REAL));
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_ratept", rift->bs, PETSC_REAL));
  }
  PetscCall(DMSwarmFinalizeFieldRegister(rift->swarm));
  PetscCall(DMSwarmSetLocalSizes(rift->swarm, nl, 4));
  /* basic migration: we write each particle's destination into DMSwarm_rank (no setter in 3.18;
     DMSetUp would reset it for a PIC swarm, so set up first) */
  PetscCall(DMSetUp(rift->swarm));
  ((DM_Swarm *)rift->swarm->data)->migrate_type = DMSWARM_MIGRATE_BASIC;
  {
    /* what the swarm holds: DMSwarm's own fields plus ours (sizes queried from the swarm) */
    const char *names[RIFT_MAX_FIELDS + 12] = {DMSwarmField_pid, DMSwarmField_rank, DMSwarmPICField_coor, DMSwarmPICField_cellid, "phase", "mass"};
    PetscInt    nf                         = 6;
    for (PetscInt f = 0; f < rift->nfield; f++)
      if (rift->field[f].off != rift->xoff && (rift->field[f].flags & RIFT_FIELD_MIGRATED)) names[nf++] = rift->field[f].name;
    if (rift->migrate_fields) names[nf++] = "rift_xref", names[nf++] = "rift_rates", names[nf++] = "rift_ratept";
    rift->nswarmfields       = nf;
    rift->swarmbytes         = 0;
    rift->swarmfieldnames[0] = 0;
    for (PetscInt f = 0; f < nf; f++) {
      PetscInt     fbs;
      PetscDataType type;
      size_t       sz;
      void        *ptr;
      PetscCall(DMSwarmGetField(rift->swarm, names[f], &fbs, &type, &ptr));
      PetscCall(DMSwarmRestoreField(rift->swarm, names[f], &fbs, &type, &ptr));
      PetscCall(PetscDataTypeGetSize(type, &sz));
      rift->swarmbytes += fbs * sz;
      if (f) PetscCall(PetscStrlcat(rift->swarmfieldnames, " ", sizeof(rift->swarmfieldnames)));
      PetscCall(PetscStrlcat(rift->swarmfieldnames, names[f], sizeof(rift->swarmfieldnames)));
    }
  }

  /* masses: reference density of the phase times dp^dim (per unit thickness in 2D) */
  st->mass.resize(nl);
  for (PetscInt i = 0; i < nl; i++) st->mass[i] = rift->phase_rho0[st->phase[i]] * std::pow(rift->dp, (PetscReal)dim);
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
    PetscInt64 c = 0;
    for (PetscInt i = 0; i < nl; i++) c += st->phase[i] == p;
    PetscCallMPI(MPI_Allreduce(&c, &rift->nphase[p], 1, MPIU_INT64, MPI_SUM, comm));
  }
  rift->nlocal  = nl;
  rift->nghost  = 0;
  rift->nglobal = rift->nstaged_global;

  /* packed state vector */
  PetscCall(RiftStateCreate(rift, nl, &rift->X));
  {
    PetscReal *x;
    PetscCall(VecGetArray(rift->X, &x));
    for (PetscInt i = 0; i < nl; i++) {
      PetscReal *xi = x + i * rift->bs;
      for (PetscInt c = 0; c < rift->bs; c++) xi[c] = 0;
      for (PetscInt d = 0; d < dim; d++) {
        xi[rift->xoff + d] = st->staged[i].x[d];
        xi[rift->voff + d] = rift->mobile[st->phase[i]] ? st->staged[i].v[d] : 0.0;
      }
    }
    PetscCall(VecRestoreArray(rift->X, &x));
  }
  PetscCall(RiftStoreResize(rift, nl, nl));
  rift->gfbs = 0;
  for (PetscInt f = 0; f < rift->nfield; f++)
    if (!(rift->field[f].flags & RIFT_FIELD_INTEGRATED) && (rift->field[f].flags & RIFT_FIELD_GHOSTED)) rift->gfbs += rift->field[f].bs;
  for (PetscInt p = 0; p < rift->npairstore; p++) st->pairs[p].start.assign((size_t)nl + 1, 0);
  PetscFunctionReturn(0);
}

/* The packed state of n local particles: one block of bs values per particle. */
PetscErrorCode RiftStateCreate(Rift rift, PetscInt n, Vec *X)
{
  PetscFunctionBegin;
  PetscCall(VecCreate(PetscObjectComm((PetscObject)rift), X));
  PetscCall(VecSetSizes(*X, n * rift->bs, PETSC_DETERMINE));
  PetscCall(VecSetBlockSize(*X, rift->bs));
  PetscCall(VecSetType(*X, VECSTANDARD));
  PetscCall(PetscObjectSetName((PetscObject)*X, "rift_state"));
  PetscFunctionReturn(0);
}

/* Copies the integrated and the migrated fields into the swarm (for a migration and RiftGetSwarm). */
PetscErrorCode RiftSyncStateToSwarm(Rift rift)
{
  const PetscReal *x;
  PetscReal       *f;
  PetscInt64      *pid;
  PetscInt        *ph;
  PetscReal       *m;
  const PetscInt   bs = rift->bs, n = rift->nlocal;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt c = 0; c < rift->nfield; c++) {
    const RiftField *fd = &rift->field[c];
    if (!(fd->flags & RIFT_FIELD_MIGRATED)) continue;
    const char *name = fd->off == rift->xoff ? DMSwarmPICField_coor : fd->name;
    PetscCall(DMSwarmGetField(rift->swarm, name, NULL, NULL, (void **)&f));
    if (fd->flags & RIFT_FIELD_INTEGRATED)
      for (PetscInt i = 0; i < n; i++)
        for (PetscInt k = 0; k < fd->bs; k++) f[i * fd->bs + k] = x[i * bs + fd->off + k];
    else
      for (PetscInt i = 0; i < n * fd->bs; i++) f[i] = rift->st->field[c][i];
    PetscCall(DMSwarmRestoreField(rift->swarm, name, NULL, NULL, (void **)&f));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(DMSwarmGetField(rift->swarm, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  PetscCall(DMSwarmGetField(rift->swarm, "phase", NULL, NULL, (void **)&ph));
  PetscCall(DMSwarmGetField(rift->swarm, "mass", NULL, NULL, (void **)&m));
  for (PetscInt i = 0; i < n; i++) {
    pid[i] = rift->st->gid[i];
    ph[i]  = rift->st->phase[i];
    m[i]   = rift->st->mass[i];
  }
  PetscCall(DMSwarmRestoreField(rift->swarm, "mass", NULL, NULL, (void **)&m));
  PetscCall(DMSwarmRestoreField(rift->swarm, "phase", NULL, NULL, (void **)&ph));
  PetscCall(DMSwarmRestoreField(rift->swarm, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  PetscFunctionReturn(0);
}

/* ---- access */
/**
 * @brief RiftGetLocalSize - the number of particles this rank owns (valid between steps).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] n    owned particles
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftGetGlobalSize(), RiftGetState()
 */
PetscErrorCode RiftGetLocalSize(Rift rift, PetscInt *n)
{
  PetscFunctionBegin;
  *n = rift->nlocal;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetGlobalSize - the number of particles on all ranks.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] n    all particles
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftGetLocalSize()
 */
PetscErrorCode RiftGetGlobalSize(Rift rift, PetscInt *n)
{
  PetscFunctionBegin;
  *n = (PetscInt)rift->nglobal;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetStateLayout - the layout of the state: a block of bs values per owned particle, with positions,
 * velocities and density at fixed offsets.
 *
 * The state holds the integrated fields of the active modules only (RiftGetFieldInfo() lists them); the layout is
 * fixed after RiftSetUp().
 *
 * @par Not collective
 *
 * @param[in]  rift   the Rift, after RiftSetUp()
 * @param[out] bs     values per particle (or NULL)
 * @param[out] xoff   offset of the dim position components (or NULL)
 * @param[out] voff   offset of the dim velocity components (or NULL)
 * @param[out] rhooff offset of the density, -1 without water and rock (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState(), RiftGetFieldInfo()
 */
PetscErrorCode RiftGetStateLayout(Rift rift, PetscInt *bs, PetscInt *xoff, PetscInt *voff, PetscInt *rhooff)
{
  PetscFunctionBegin;
  if (bs) *bs = rift->bs;
  if (xoff) *xoff = rift->xoff;
  if (voff) *voff = rift->voff;
  if (rhooff) *rhooff = rift->rhooff;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetState - read access to the state of the owned particles: bs values per particle in local order
 * (RiftGetStateLayout()).
 *
 * The local order and the number of particles change at migrations and reorderings, so the array is valid only
 * until the next step; pair every call with RiftRestoreState().
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] x    the state
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRestoreState(), RiftGetStateLayout(), RiftGetGlobalIds(), RiftGetField()
 */
PetscErrorCode RiftGetState(Rift rift, const PetscReal **x)
{
  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, x));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRestoreState - ends the access RiftGetState() gave.
 *
 * @par Not collective
 *
 * @param[in]     rift the Rift
 * @param[in,out] x    the array of RiftGetState()
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState()
 */
PetscErrorCode RiftRestoreState(Rift rift, const PetscReal **x)
{
  PetscFunctionBegin;
  PetscCall(VecRestoreArrayRead(rift->X, x));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPhases - the phase (RiftPhase) of each owned particle, in local order; valid until the next step.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] p    nlocal phases (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState(), RiftGetGlobalIds()
 */
PetscErrorCode RiftGetPhases(Rift rift, const PetscInt **p)
{
  PetscFunctionBegin;
  *p = rift->st->phase.data();
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetGlobalIds - the global id of each owned particle (its order of addition in the scene), in local
 * order; valid until the next step.
 *
 * Global ids do not depend on the number of ranks: compare runs particle by particle with them.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] g    nlocal global ids (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState(), RiftAddParticles()
 */
PetscErrorCode RiftGetGlobalIds(Rift rift, const PetscInt64 **g)
{
  PetscFunctionBegin;
  *g = rift->st->gid.data();
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetMasses - the mass of each owned particle (kg; per unit thickness in 2D), in local order; valid until
 * the next step.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] m    nlocal masses (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState()
 */
PetscErrorCode RiftGetMasses(Rift rift, const PetscReal **m)
{
  PetscFunctionBegin;
  *m = rift->st->mass.data();
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPressures - the pressure field of the water module (Pa), one value per owned particle in local order,
 * set for the water particles from their equation of state at each right-hand side; valid until the next step.
 *
 * An error in a scene without water.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] p    nlocal pressures (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftProbePressure(), RiftGetField()
 */
PetscErrorCode RiftGetPressures(Rift rift, const PetscReal **p)
{
  PetscFunctionBegin;
  PetscCheck(rift->aux_pressure >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "This scene has no pressure field (no water)");
  *p = RiftFieldArray(rift, rift->aux_pressure);
  PetscFunctionReturn(0);
}

/**
 * @brief RiftComputeEnergy - the kinetic energy and the gravitational potential energy, -sum m g.x, of all mobile
 * particles (J; per unit thickness in 2D).
 *
 * Water and rock are mobile, walls are not (rock of a motion group counts, at its prescribed velocity); with rock,
 * RiftRockComputeEnergy() gives the elastic and the contact energy.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] ekin the kinetic energy (or NULL)
 * @param[out] epot the potential energy (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_monitor_energy <file>` - a CSV of both (and of the rock's) at every step
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockComputeEnergy(), RiftMonitorSet()
 */
PetscErrorCode RiftComputeEnergy(Rift rift, PetscReal *ekin, PetscReal *epot)
{
  const PetscReal *x;
  PetscReal        e[2] = {0, 0}, eg[2];

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (!rift->mobile[rift->st->phase[i]]) continue;
    const PetscReal *xi = x + i * rift->bs, m = rift->st->mass[i];
    for (PetscInt d = 0; d < rift->dim; d++) {
      e[0] += 0.5 * m * xi[rift->voff + d] * xi[rift->voff + d];
      e[1] -= m * rift->g[d] * xi[rift->xoff + d];
    }
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(e, eg, 2, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  if (ekin) *ekin = eg[0];
  if (epot) *epot = eg[1];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftProbePressure - the water pressure at a point: the Shepard-normalised SPH interpolation of the water
 * particles within the kernel support (Pa); 0 where there is none.
 *
 * @par Collective
 * on the Rift's communicator: a reduction; every rank passes the same point.
 *
 * @param[in]  rift the Rift, after RiftSetUp(), with water
 * @param[in]  xp   the point, dim entries (m)
 * @param[out] p    the pressure
 *
 * @par Options Database Keys
 * - `-rift_monitor_probe <file>` with `-rift_monitor_probe_points x0,y0,...` - a CSV of the pressure at points
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetPressures(), RiftKernelEvaluate()
 */
PetscErrorCode RiftProbePressure(Rift rift, const PetscReal xp[], PetscReal *p)
{
  const PetscReal *x;
  PetscReal        s[2] = {0, 0}, sg[2];
  const PetscReal *P;

  PetscFunctionBegin;
  PetscCall(RiftGetPressures(rift, &P));
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_WATER) continue;
    const PetscReal *xi = x + i * rift->bs;
    PetscReal        r2 = 0, W, dW;
    for (PetscInt d = 0; d < rift->dim; d++) r2 += (xi[rift->xoff + d] - xp[d]) * (xi[rift->xoff + d] - xp[d]);
    if (r2 >= rift->rc * rift->rc) continue;
    PetscCall(RiftKernelEvaluate(rift, std::sqrt(r2), &W, &dW));
    const PetscReal vol = rift->st->mass[i] / xi[rift->rhooff];
    s[0] += P[i] * W * vol;
    s[1] += W * vol;
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(s, sg, 2, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  *p = sg[1] > 0 ? sg[0] / sg[1] : 0.0;
  PetscFunctionReturn(0);
}

/*
  RiftKDKFinalKick_Private - the kick that ends a kick-drift-kick step (every integrated entry but the positions:
  x += dt/2 f), fused with the checks of the new state that RiftCheckState() reports and with the measure of the
  Verlet test (RiftNeighborsCheck), so the step streams the state once instead of three times.
*/
PetscErrorCode RiftKDKFinalKick_Private(Rift rift, PetscReal *x, const PetscReal *f, PetscReal hdt, PetscReal dt, PetscInt np)
{
  const PetscInt   bs = rift->bs, D = rift->dim, xo = rift->xoff, vo = rift->voff;
  const PetscReal *xref = rift->st->nb.xref.data();
  PetscInt         badf = -1, badd = -1;
  const PetscInt  *phase = rift->st->phase.data();
  PetscReal        dmax[RIFT_NUM_PHASES] = {0}, vmax[RIFT_NUM_PHASES] = {0}, dvmax[RIFT_NUM_PHASES] = {0}, lo[3], hi[3];

  PetscFunctionBegin;
  PetscCheck(np == rift->nlocal, PETSC_COMM_SELF, PETSC_ERR_PLIB, "KDK step over %" PetscInt_FMT " particles, Rift has %" PetscInt_FMT, np, rift->nlocal);
  for (PetscInt d = 0; d < D; d++) { /* periodic positions are wrapped at the next list rebuild */
    lo[d] = rift->periodic[d] ? -PETSC_MAX_REAL : rift->lo[d];
    hi[d] = rift->periodic[d] ? PETSC_MAX_REAL : rift->hi[d];
  }
  for (PetscInt i = 0; i < np; i++) {
    PetscReal       *xi = x + (size_t)i * bs;
    const PetscReal *fi = f + (size_t)i * bs;
    bool             fin = true, in = true;
    if (xo == 0) /* positions first (Rift's layout) */
      for (PetscInt c = D; c < bs; c++) xi[c] += hdt * fi[c];
    else
      for (PetscInt c = 0; c < bs; c++)
        if (c < xo || c >= xo + D) xi[c] += hdt * fi[c];
    for (PetscInt c = 0; c < bs; c++) fin = fin && std::isfinite(xi[c]);
    PetscReal r2 = 0, v2 = 0;
    for (PetscInt d = 0; d < D; d++) {
      const PetscReal dd = xi[xo + d] - xref[(size_t)i * D + d], v = xi[vo + d];
      r2 += dd * dd;
      v2 += v * v;
      in = in && xi[xo + d] >= lo[d] && xi[xo + d] <= hi[d];
    }
    if (!fin && badf < 0) badf = i;
    if (!in && badd < 0) badd = i;
    const PetscReal r = std::sqrt(r2), v = std::sqrt(v2);
    const PetscInt  p = phase[i]; /* each phase has its skin (RiftNeighborsCheck) */
    dmax[p]  = PetscMax(dmax[p], r);
    vmax[p]  = PetscMax(vmax[p], v);
    dvmax[p] = PetscMax(dvmax[p], r + 2.0 * dt * v);
  }
  rift->chk.valid     = PETSC_TRUE;
  rift->chk.badfinite = badf;
  rift->chk.baddomain = badd;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) rift->chk.dmax[p] = dmax[p], rift->chk.vmax[p] = vmax[p], rift->chk.dvmax[p] = dvmax[p];
  rift->chk.dt        = dt;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftCheckState(Rift rift, PetscInt step)
{
  const PetscReal *x;
  PetscInt         bad = -1, badfinite = -1;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_Checks, rift, 0, 0, 0));
  PetscCall(VecGetArrayRead(rift->X, &x));
  if (rift->chk.valid) badfinite = rift->chk.badfinite, bad = rift->chk.baddomain; /* found by the end-of-step pass */
  else
    for (PetscInt i = 0; i < rift->nlocal && bad < 0 && badfinite < 0; i++) {
      const PetscReal *xi = x + i * rift->bs;
      for (PetscInt c = 0; c < rift->bs; c++)
        if (!std::isfinite(xi[c])) badfinite = i;
      for (PetscInt d = 0; d < rift->dim; d++) /* periodic positions are wrapped at the next list rebuild */
        if (!rift->periodic[d] && !(xi[rift->xoff + d] >= rift->lo[d] && xi[rift->xoff + d] <= rift->hi[d])) bad = i;
    }
  if (badfinite >= 0) bad = -1; /* one message: the non-finite value first */
  PetscCall(RiftParticleError(rift, badfinite, badfinite >= 0 ? x + badfinite * rift->bs + rift->xoff : NULL, PETSC_ERR_FP, "has a non-finite state value (the run became unstable: lower -rift_cfl or check the material parameters)", step));
  {
    char msg[512];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "left the domain [%g, %g] x [%g, %g]%s (a wall leaks or the time step is too large; enlarge the domain or check the walls)", (double)rift->lo[0], (double)rift->hi[0], (double)rift->lo[1], (double)rift->hi[1], rift->dim == 3 ? " x [...]" : ""));
    PetscCall(RiftParticleError(rift, bad, bad >= 0 ? x + bad * rift->bs + rift->xoff : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, step));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(PetscLogEventEnd(RIFT_Checks, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}
