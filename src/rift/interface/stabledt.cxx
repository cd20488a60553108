/* The largest stable time step: CFL, force and viscous limits per phase, and the modules' own (docs/physics.md §6). */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

/**
 * @brief RiftComputeStableTimeStep - the largest stable time step of the current state (docs/physics.md §6).
 *
 * The minimum over the phases of the CFL limit cfl h_p / max(c + |v|) (the rock with its own CFL number,
 * RiftSetRockCFL()) and of the viscous limit cvisc h_p^2 / nu, of the force limit cforce sqrt(h / max|a|) with the
 * smaller h of water and rock, and of each module's own limit (contact: cdt sqrt(m / (k_n A))), from the rates of the
 * last right-hand side.  TSADAPTRIFT takes it as the next step; with another TSAdapt a larger step is clipped to it
 * (with a warning), and with -ts_adapt_type none a fixed -ts_dt above it is an error.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] dt   the stable step (s)
 *
 * @par Options Database Keys
 * - `-rift_cfl <0.25>` - CFL number of the water and the walls
 * - `-rift_cfl_rock <0.35>` - CFL number of the rock
 * - `-rift_cforce <0.25>` - force number
 * - `-rift_cvisc <0.125>` - viscous number
 * - `-rift_contact_cdt <0.2>` - contact number (RIFTPHYSICSCONTACT)
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRockCFL(), RiftSetFromOptions(), TSADAPTRIFT
 */
PetscErrorCode RiftComputeStableTimeStep(Rift rift, PetscReal *dt)
{
  PetscReal l = PETSC_MAX_REAL, g;

  PetscFunctionBegin;
  const PetscReal h = PetscMin(rift->hph[RIFT_PHASE_WATER], rift->hph[RIFT_PHASE_ROCK]); /* the smaller h of the phases binds */
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) { /* each phase at its own h, signal speed and CFL number */
    const PetscReal cfl = p == RIFT_PHASE_ROCK && rift->cfl_rock > 0 ? rift->cfl_rock : rift->cfl, hp = rift->hph[p];
    if (rift->maxsignal[p] > 0) l = PetscMin(l, cfl * hp / rift->maxsignal[p]);
    if (rift->maxvisc[p] > 0) l = PetscMin(l, rift->cvisc * hp * hp / rift->maxvisc[p]);
  }
  if (rift->maxacc > 0) l = PetscMin(l, rift->cforce * std::sqrt(h / rift->maxacc));
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->stabledt) {
      PetscReal m = PETSC_MAX_REAL;
      PetscCall((*rift->phys[k]->ops->stabledt)(rift->phys[k], &m));
      l = PetscMin(l, m);
    }
  PetscCallMPI(MPI_Allreduce(&l, &g, 1, MPIU_REAL, MPI_MIN, PetscObjectComm((PetscObject)rift)));
  PetscCheck(g < PETSC_MAX_REAL, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "No physics module limits the time step (no mobile particles?): give -ts_dt with -ts_adapt_type none");
  *dt = g;
  PetscFunctionReturn(0);
}
