/* Oscillating cantilever plate (Gray, Monaghan & Swift 2001; docs/validation.md): a plate L long and H
   thick clamped over its first `clamp` length (fixed rock particles, motion group 1, bonded to the
   plate), started with the first bending mode v_y = Vf c0 f(x)/f(L), kL = 1.875, c0 = sqrt(K/rho).
   No gravity, no failure. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENEPLATE
 * @brief RIFTSCENEPLATE - "plate": the oscillating cantilever plate (Gray, Monaghan & Swift 2001), a plate L long and H
 * thick clamped over its first `clamp` length, started in its first bending mode.
 *
 * The clamp is fixed rock (motion group 1) bonded to the plate; the plate starts with v_y = vf c0 f(x)/f(L) of the
 * first clamped-free mode (kL = 1.875), c0 = sqrt(K/rho), or with -rift_plate_free of the first free-free mode (kL =
 * 4.730) without a clamp.  dp = H/nh, h/dp 1.3; rubber-like material rho 1000 kg/m^3, E 2 MPa, nu 0.3975, no failure,
 * no gravity.  Module: rock.
 *
 * @par Options Database Keys
 * - `-rift_plate_length <0.2>` - free length L (m)
 * - `-rift_plate_thickness <0.02>` - thickness H (m)
 * - `-rift_plate_clamp <0.06>` - clamped length (m)
 * - `-rift_plate_nh <10>` - particles through the thickness, H/dp (at least 3)
 * - `-rift_plate_vf <0.01>` - initial tip speed in units of c0, in [0, 0.2)
 * - `-rift_plate_free <false>` - a free-free plate instead of the cantilever
 * - `-rift_plate_tmax <0.6>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex5_plate.cxx
 *
 * @see RIFTSCENEWATERPLATE, RiftSetBody(), RIFTPHYSICSROCK
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Plate(Rift rift)
{
  PetscReal L = 0.2, H = 0.02, Lc = 0.06, vf = 0.01, hfac = 1.3, tmax = 0.6;
  PetscInt  nh = 10;
  PetscBool freefree = PETSC_FALSE;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m = {1000.0, 2e6, 0.3975, 0, 0, 0, 1.0};

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift cantilever plate scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_plate_length", "Free length L", "RIFTSCENEPLATE", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_plate_thickness", "Thickness H", "RIFTSCENEPLATE", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_plate_clamp", "Clamped length", "RIFTSCENEPLATE", Lc, &Lc, NULL));
  PetscCall(PetscOptionsInt("-rift_plate_nh", "Particles through the thickness (H/dp)", "RIFTSCENEPLATE", nh, &nh, NULL));
  PetscCall(PetscOptionsReal("-rift_plate_vf", "Initial tip speed in units of c0 = sqrt(K/rho)", "RIFTSCENEPLATE", vf, &vf, NULL));
  PetscCall(PetscOptionsReal("-rift_plate_tmax", "Default final time", "RIFTSCENEPLATE", tmax, &tmax, NULL));
  PetscCall(PetscOptionsBool("-rift_plate_free", "A free-free plate (no clamp; first free-free mode, kL = 4.730) instead of the cantilever", "RIFTSCENEPLATE", freefree, &freefree, NULL));
  PetscOptionsEnd();
  PetscCheck(L > 0 && H > 0 && Lc > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Plate length %g, thickness %g and clamp %g must be positive", (double)L, (double)H, (double)Lc);
  PetscCheck(nh >= 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_plate_nh %" PetscInt_FMT " must be at least 3", nh);
  PetscCheck(vf >= 0 && vf < 0.2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_plate_vf %g must lie in [0, 0.2): small oscillations", (double)vf);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, H / nh, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscReal dp, h;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  const PetscReal amp = 0.8 * L + 4 * h, lo[2] = {-Lc - 4 * h, -amp}, hi[2] = {L + 4 * h, amp};
  PetscCall(RiftSetDomain(rift, lo, hi));
  /* first mode of a clamped-free beam, or of a free-free one */
  const PetscReal kL = freefree ? 4.730040744862704 : 1.875104068711961, k = kL / L;
  const PetscReal Q = freefree ? (std::cosh(kL) - std::cos(kL)) / (std::sinh(kL) - std::sin(kL)) : (std::cos(kL) + std::cosh(kL)) / (std::sin(kL) + std::sinh(kL));
  auto            f  = [&](PetscReal x) { return freefree ? std::cosh(k * x) + std::cos(k * x) - Q * (std::sinh(k * x) + std::sin(k * x)) : (std::cos(k * x) - std::cosh(k * x)) - Q * (std::sin(k * x) - std::sinh(k * x)); };
  const PetscReal K = m.E / (3 * (1 - 2 * m.nu)), c0 = std::sqrt(K / m.rho0);
  if (!freefree) {
    PetscReal clo[2] = {-Lc, -0.5 * H}, chi[2] = {0, 0.5 * H};
    PetscCall(RiftSetBody(rift, 0, 1));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, clo, chi, NULL));
    PetscCall(RiftRockAddClampFace(rift, 1, 0, -0.5 * dp)); /* -rift_rock_clamp_mirror: through the held column */
  }
  {
    const PetscInt         nx = (PetscInt)std::floor(L / dp + 1e-9);
    std::vector<PetscReal> x, v;
    for (PetscInt j = 0; j < nh; j++)
      for (PetscInt i = 0; i < nx; i++) {
        const PetscReal xx = (i + 0.5) * dp;
        x.push_back(xx), x.push_back(-0.5 * H + (j + 0.5) * dp);
        v.push_back(0), v.push_back(vf * c0 * f(xx) / f(L));
      }
    PetscCall(RiftSetBody(rift, 0, 0));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), v.data(), NULL));
  }
  PetscFunctionReturn(0);
}
