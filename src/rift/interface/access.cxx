/* Particle access for programs and monitors: sizes, the state and its layout, phases, ids, masses, pressures, ghosts and load balance. */
#include <rift/private/riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <cmath>
#include <algorithm>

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
 * It drops as particles leave through open faces (RiftGetRemoved() counts them); global ids keep their values, so
 * after a removal they are no longer 0 to n - 1.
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
