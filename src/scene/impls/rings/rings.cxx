/* Colliding rubber rings (Gray, Monaghan & Swift 2001; docs/validation.md): two elastic rings, inner
   radius r_in, outer r_out, centres at (-/+ d, 0), moving towards each other at -/+ vf c0 with
   c0 = sqrt(K/rho).  Each ring is its own body, so they meet by contact; no failure, no gravity.
   Particles on concentric circles of spacing dp (ring lattice), spacing dp along each circle. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENERINGS
 * @brief RIFTSCENERINGS - "rings": two colliding rubber rings (Gray, Monaghan & Swift 2001).
 *
 * Two elastic rings of inner radius r_in and outer radius r_out, centres at (-/+ offset, 0), move towards each other at
 * -/+ vf c0, c0 = sqrt(K/rho).  Each ring is its own body, so they meet by frictionless contact; no failure, no gravity.
 * The particles lie on concentric circles of spacing dp, at spacing dp along each circle; h/dp 1.5; rho 1 kg/m^3, E 10
 * MPa, nu 0.3975 (the paper's scaled units).  Modules: rock, contact.
 *
 * @par Options Database Keys
 * - `-rift_rings_rin <0.03>` - inner radius (m)
 * - `-rift_rings_rout <0.04>` - outer radius (m)
 * - `-rift_rings_offset <0.041>` - the centres at -/+ offset on the x axis (m), at least r_out
 * - `-rift_rings_vf <0.059>` - speed of each ring in units of c0, in [0, 0.5)
 * - `-rift_rings_dp <1e-3>` - particle spacing (m; Gray et al.: 5e-4)
 * - `-rift_rings_kn <0>` - contact stiffness (Pa/m; 0: 2 E/dp)
 * - `-rift_rings_tmax <3e-4>` - default final time (s)
 *
 * @par Level
 * advanced
 *
 * @par Tutorial
 * none: the test stability_rings (tests/test_rock_stability.cxx)
 *
 * @see RIFTSCENEBLOCKS, RIFTSCENETENSION, RIFTPHYSICSCONTACT
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Rings(Rift rift)
{
  PetscReal        rin = 0.03, rout = 0.04, d = 0.041, vf = 0.059, dp = 1e-3, hfac = 1.5, kn = 0, tmax = 3e-4;
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m    = {1.0, 1e7, 0.3975, 0, 0, 0, 1.0};

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift colliding rings scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_rings_rin", "Inner radius", "RIFTSCENERINGS", rin, &rin, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_rout", "Outer radius", "RIFTSCENERINGS", rout, &rout, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_offset", "Centres at -/+ offset on the x axis", "RIFTSCENERINGS", d, &d, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_vf", "Speed of each ring in units of c0 = sqrt(K/rho)", "RIFTSCENERINGS", vf, &vf, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_dp", "Particle spacing (Gray et al.: 5e-4)", "RIFTSCENERINGS", dp, &dp, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_kn", "Contact stiffness (Pa/m; 0: 2 E/dp)", "RIFTSCENERINGS", kn, &kn, NULL));
  PetscCall(PetscOptionsReal("-rift_rings_tmax", "Default final time (s)", "RIFTSCENERINGS", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(rin > 0 && rout > rin, comm, PETSC_ERR_ARG_OUTOFRANGE, "Ring radii must satisfy 0 < r_in %g < r_out %g", (double)rin, (double)rout);
  PetscCheck(d >= rout, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_rings_offset %g must be at least r_out %g: the rings would overlap", (double)d, (double)rout);
  PetscCheck(dp > 0 && dp <= 0.5 * (rout - rin), comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_rings_dp %g must lie in (0, (r_out - r_in)/2]", (double)dp);
  PetscCheck(vf >= 0 && vf < 0.5, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_rings_vf %g must lie in [0, 0.5)", (double)vf);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftContactSetParameters(rift, kn > 0 ? kn : 2 * m.E / dp, 0.0));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscReal dpr, h;
  PetscCall(RiftGetSpacing(rift, &dpr, &h));
  const PetscReal K = m.E / (3 * (1 - 2 * m.nu)), c0 = std::sqrt(K / m.rho0), ext = d + rout + 0.5 * (rout - rin) + 4 * h;
  const PetscReal lo[2] = {-ext - d, -ext}, hi[2] = {ext + d, ext};
  PetscCall(RiftSetDomain(rift, lo, hi));
  const PetscInt nr = (PetscInt)std::floor((rout - rin) / dpr + 1e-9);
  for (PetscInt b = 0; b < 2; b++) {
    const PetscReal        xc = b ? d : -d, vx = (b ? -1 : 1) * vf * c0;
    std::vector<PetscReal> x, v;
    for (PetscInt j = 0; j < nr; j++) {
      const PetscReal r  = rin + (j + 0.5) * (rout - rin) / nr;
      const PetscInt  na = (PetscInt)std::round(2 * M_PI * r / dpr);
      for (PetscInt i = 0; i < na; i++) {
        const PetscReal a = 2 * M_PI * (i + 0.5 * (j % 2)) / na;
        x.push_back(xc + r * std::cos(a)), x.push_back(r * std::sin(a));
        v.push_back(vx), v.push_back(0);
      }
    }
    PetscCall(RiftSetBody(rift, b, 0));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), v.data(), NULL));
  }
  PetscFunctionReturn(0);
}
