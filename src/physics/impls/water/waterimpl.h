/* The water module's private API for the modules that serve it (wall) or join it to the rock (coupling): its
   equation of state and parameters.  One declaration here instead of one in each user. */
#ifndef RIFT_WATERIMPL_H
#define RIFT_WATERIMPL_H
#include <rift/private/riftimpl.h>

/* rho from P by the water's Tait equation of state (docs/physics.md §4) */
PETSC_INTERN PetscErrorCode RiftWaterDensityFromPressure(RiftPhysics, PetscReal P, PetscReal *rho);
/* rho0, c0 and the artificial viscosity alpha, beta of the water module */
PETSC_INTERN PetscErrorCode RiftWaterGetParameters_Private(RiftPhysics, PetscReal *rho0, PetscReal *c0, PetscReal *alpha, PetscReal *beta);
#endif
