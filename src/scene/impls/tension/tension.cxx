/* A plate pulled in tension (stability case for the tensile instability): a plate L x H whose end
   strips of width -rift_tension_grip (motion groups 1 and 2, bonded to the plate) move apart at
   -/+ v_end, with v_end = rate L/2; the plate starts with the matching linear velocity field
   v_x = rate x (no shock at the grips).  Elastic (no failure), no gravity; artificial stress as the
   rock module's option -rift_rock_artificial_stress sets it. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENETENSION
 * @brief RIFTSCENETENSION - "tension": a plate pulled in tension, the stability case of the tensile instability.
 *
 * A plate L x H whose end strips (grips, motion groups 1 and 2, bonded to the plate) move apart at -/+ rate L/2; the
 * plate starts with the matching linear velocity field v_x = rate x, so there is no shock at the grips.  dp = H/nh,
 * h/dp 1.3; rho 1000 kg/m^3, E 10 MPa, nu 0.3; elastic (no failure), no gravity; the artificial stress as
 * -rift_rock_artificial_stress sets it (without it the plate clumps).  Module: rock.
 *
 * @par Options Database Keys
 * - `-rift_tension_length <0.2>` - free length L between the grips (m)
 * - `-rift_tension_height <0.04>` - height H (m)
 * - `-rift_tension_grip <0.02>` - width of each grip (m)
 * - `-rift_tension_nh <20>` - particles through the height, H/dp (at least 3)
 * - `-rift_tension_rate <2>` - nominal strain rate (1/s)
 * - `-rift_tension_tmax <0.025>` - default final time (s)
 *
 * @par Level
 * advanced
 *
 * @par Tutorial
 * none: the tests stability_tension* (tests/test_rock_stability.cxx)
 *
 * @see RiftRockSetArtificialStress(), RIFTSCENERINGS, RIFTSCENEBLOCKS
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Tension(Rift rift)
{
  PetscReal        L = 0.2, H = 0.04, grip = 0.02, rate = 2.0, hfac = 1.3, tmax = 0.025;
  PetscInt         nh = 20;
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m    = {1000.0, 1e7, 0.3, 0, 0, 0, 1.0};

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift plate-in-tension scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_tension_length", "Free length L between the grips", "RIFTSCENETENSION", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_tension_height", "Height H", "RIFTSCENETENSION", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_tension_grip", "Width of each grip (moving end strip)", "RIFTSCENETENSION", grip, &grip, NULL));
  PetscCall(PetscOptionsInt("-rift_tension_nh", "Particles through the height (H/dp)", "RIFTSCENETENSION", nh, &nh, NULL));
  PetscCall(PetscOptionsReal("-rift_tension_rate", "Nominal strain rate (1/s): the grips move at -/+ rate L/2", "RIFTSCENETENSION", rate, &rate, NULL));
  PetscCall(PetscOptionsReal("-rift_tension_tmax", "Default final time (s)", "RIFTSCENETENSION", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(L > 0 && H > 0 && grip > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Length %g, height %g and grip %g must be positive", (double)L, (double)H, (double)grip);
  PetscCheck(nh >= 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tension_nh %" PetscInt_FMT " must be at least 3", nh);
  PetscCheck(rate >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tension_rate %g must be non-negative", (double)rate);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, H / nh, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscReal dp, h;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  const PetscReal Lt = L + 2 * grip, grow = rate * tmax * Lt + 0.5 * Lt;
  const PetscReal lo[2] = {-0.5 * Lt - grow - 4 * h, -H - 4 * h}, hi[2] = {0.5 * Lt + grow + 4 * h, H + 4 * h};
  PetscCall(RiftSetDomain(rift, lo, hi));
  const PetscInt nx = (PetscInt)std::round(Lt / dp);
  std::vector<PetscReal> x[3], v[3];
  for (PetscInt j = 0; j < nh; j++)
    for (PetscInt i = 0; i < nx; i++) {
      const PetscReal xx = -0.5 * Lt + (i + 0.5) * dp, yy = -0.5 * H + (j + 0.5) * dp;
      const PetscInt  g  = xx < -0.5 * L ? 1 : (xx > 0.5 * L ? 2 : 0);
      x[g].push_back(xx), x[g].push_back(yy);
      v[g].push_back(g == 1 ? -0.5 * rate * L : (g == 2 ? 0.5 * rate * L : rate * xx)), v[g].push_back(0);
    }
  for (PetscInt g = 0; g < 3; g++) {
    PetscCall(RiftSetBody(rift, 0, g));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x[g].size() / 2), x[g].data(), v[g].data(), NULL));
  }
  PetscFunctionReturn(0);
}
