/* Gravity on every mobile particle; -rift_gravity overrides the scene's vector. */
#include <rift/private/riftimpl.h>

static PetscErrorCode SetFromOptions_Gravity(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Rift      rift = p->rift;
  PetscInt  n    = rift->dim;
  PetscReal g[RIFT_MAX_DIM];
  PetscBool flg;

  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) g[d] = rift->g[d];
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift gravity options");
  PetscCall(PetscOptionsRealArray("-rift_gravity", "Gravity vector (m/s^2), one value per dimension", "RiftSetGravity", g, &n, &flg));
  PetscOptionsHeadEnd();
  if (flg) {
    PetscCheck(n == rift->dim, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_SIZ, "-rift_gravity needs %" PetscInt_FMT " components, got %" PetscInt_FMT, rift->dim, n);
    PetscCall(RiftSetGravity(rift, g));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Gravity(RiftPhysics p)
{
  Rift            rift = p->rift;
  const PetscInt  bs = rift->bs, vo = rift->voff, dim = rift->dim;
  const PetscInt *ph = rift->st->phase.data();

  PetscFunctionBegin;
  for (PetscInt i = 0; i < rift->nlocal; i++)
    if (rift->mobile[ph[i]])
      for (PetscInt d = 0; d < dim; d++) rift->F[i * bs + vo + d] += rift->g[d];
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Gravity(RiftPhysics p, PetscViewer viewer)
{
  Rift rift = p->rift;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "gravity: (%g, %g, %g)\n", (double)rift->g[0], (double)rift->g[1], rift->dim == 3 ? (double)rift->g[2] : 0.0));
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSGRAVITY
 * @brief RIFTPHYSICSGRAVITY - "gravity": the gravity vector on every mobile particle, water and rock (rock of a motion
 * group g > 0 keeps its prescribed velocity).
 *
 * The scene sets the vector (RiftSetGravity()) or a function of time (RiftSetGravityFunction()); -rift_gravity
 * overrides a constant one.
 *
 * @par Options Database Keys
 * - `-rift_gravity <gx,gy[,gz]>` - the gravity vector (m/s^2), one value per dimension
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetGravity(), RiftSetGravityFunction(), RiftComputeEnergy()
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Gravity(RiftPhysics p)
{
  PetscFunctionBegin;
  /* runs first: nothing declares to run before it */
  p->ops->setfromoptions = SetFromOptions_Gravity;
  p->ops->rhs            = RHS_Gravity;
  p->ops->view           = View_Gravity;
  PetscFunctionReturn(0);
}
