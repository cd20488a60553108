/* Probes of the state (collective): energies, and the water pressure at a point. */
#include <rift/private/riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <cmath>
#include <algorithm>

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
