/* 2D dam break (Martin & Moyce 1952; Koshizuka & Oka 1996; docs/validation.md): a water column of
   width a and height H at the left wall of a tank of length L; the column is released at t = 0.
   Defaults: a = 0.5, H = 2a (Martin-Moyce n^2 = 2), L = 5.366 H, probe height 0.2 H. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENEDAMBREAK
 * @brief RIFTSCENEDAMBREAK - "dambreak", the default scene: the 2D dam break (Martin & Moyce 1952; Koshizuka & Oka
 * 1996), a water column of width a and height H released at t = 0 at the left wall of a tank of length L.
 *
 * The column (dp = a/nx, h/dp 1.5) starts hydrostatic, so no pressure wave is released with it; walls on the bottom,
 * the left and (by default) the right of the tank.  Modules: water (rho0 1000 kg/m^3, c0 = 10 sqrt(2 g H)), wall,
 * gravity.  The defaults give the Martin-Moyce n^2 = 2 column.
 *
 * @par Options Database Keys
 * - `-rift_dambreak_width <0.5>` - column width a (m)
 * - `-rift_dambreak_height <1>` - column height H (m)
 * - `-rift_dambreak_length <5.366 H>` - tank length L (m)
 * - `-rift_dambreak_tank_height <1.5 H>` - height of the tank walls (m)
 * - `-rift_dambreak_nx <50>` - particles across the column, a/dp (at least 2)
 * - `-rift_dambreak_g <9.81>` - magnitude of gravity (m/s^2)
 * - `-rift_dambreak_far_wall <true>` - close the tank with a right wall
 * - `-rift_dambreak_tmax <1.5>` - default final time (s)
 *
 * @par Level
 * beginner
 *
 * @par Tutorial
 * tutorials/ex2_dambreak.cxx
 *
 * @see RIFTSCENETANK, RIFTSCENEGATE, RIFTPHYSICSWATER
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_DamBreak(Rift rift)
{
  PetscReal a = 0.5, H = 1.0, L = -1, Ht = -1, gmag = 9.81, tmax = 1.5;
  PetscInt  nx = 50;
  PetscBool farwall = PETSC_TRUE;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift dam break scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_dambreak_width", "Column width a", "RIFTSCENEDAMBREAK", a, &a, NULL));
  PetscCall(PetscOptionsReal("-rift_dambreak_height", "Column height H", "RIFTSCENEDAMBREAK", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_dambreak_length", "Tank length L (default 5.366 H)", "RIFTSCENEDAMBREAK", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_dambreak_tank_height", "Height of the tank walls (default 1.5 H)", "RIFTSCENEDAMBREAK", Ht, &Ht, NULL));
  PetscCall(PetscOptionsInt("-rift_dambreak_nx", "Particles across the column width (a/dp)", "RIFTSCENEDAMBREAK", nx, &nx, NULL));
  PetscCall(PetscOptionsReal("-rift_dambreak_g", "Magnitude of gravity", "RIFTSCENEDAMBREAK", gmag, &gmag, NULL));
  PetscCall(PetscOptionsBool("-rift_dambreak_far_wall", "Close the tank with a far (right) wall", "RIFTSCENEDAMBREAK", farwall, &farwall, NULL));
  PetscCall(PetscOptionsReal("-rift_dambreak_tmax", "Default final time", "RIFTSCENEDAMBREAK", tmax, &tmax, NULL));
  PetscOptionsEnd();
  if (L < 0) L = 5.366 * H;
  if (Ht < 0) Ht = 1.5 * H;
  PetscCheck(a > 0 && H > 0 && L > 0 && Ht > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Column width %g, height %g, tank length %g and wall height %g must be positive", (double)a, (double)H, (double)L, (double)Ht);
  PetscCheck(a <= L, comm, PETSC_ERR_ARG_OUTOFRANGE, "Column width %g exceeds the tank length %g: the column does not fit; lower -rift_dambreak_width or raise -rift_dambreak_length", (double)a, (double)L);
  PetscCheck(H <= Ht, comm, PETSC_ERR_ARG_OUTOFRANGE, "Column height %g exceeds the tank wall height %g: raise -rift_dambreak_tank_height", (double)H, (double)Ht);
  PetscCheck(nx >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_dambreak_nx %" PetscInt_FMT " must be at least 2", nx);
  PetscCheck(gmag > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_dambreak_g %g must be positive", (double)gmag);

  const PetscReal g[2] = {0, -gmag};
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, a / nx, 1.5));
  PetscCall(RiftSetGravity(rift, g));
  /* docs/physics.md §4: c0 = 10 x the largest speed, sqrt(2 g H) */
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 10.0 * std::sqrt(2.0 * gmag * H)));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWALL));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));

  PetscReal dp, h;
  PetscInt  nl;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetNumLayers(rift, &nl));
  /* headroom: the domain reaches a wall height above the walls (at least 3 H), and what splashes over the walls or
     out of the top leaves through open faces (docs/boundaries.md); only the floor's face is closed.  The side faces
     are the walls' outer surfaces, so that what leaves there beside a wall crossed it (a leak) and what leaves
     above it went over the top */
  const PetscReal margin = (nl + 2) * dp, lo[2] = {-nl * dp, -margin}, hi[2] = {L + nl * dp, PetscMax(3.0 * H, 2.0 * Ht) + margin};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMIN, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMAX, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_YMAX, PETSC_TRUE));
  {
    const PetscInt         nxc = (PetscInt)std::floor(a / dp + 1e-9), nyc = (PetscInt)std::floor(H / dp + 1e-9);
    std::vector<PetscReal> x, p0;
    for (PetscInt j = 0; j < nyc; j++)
      for (PetscInt i = 0; i < nxc; i++) {
        const PetscReal y = (j + 0.5) * dp;
        x.push_back((i + 0.5) * dp);
        x.push_back(y);
        p0.push_back(1000.0 * gmag * (H - y)); /* hydrostatic start: no pressure wave at release */
      }
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, nxc * nyc, x.data(), NULL, p0.data()));
  }
  {
    const PetscReal blo[2] = {0, 0}, bhi[2] = {L, Ht};
    PetscCall(RiftAddWallLayers(rift, blo, bhi, nl, 1 | (farwall ? 2 : 0) | 4, NULL));
  }
  PetscFunctionReturn(0);
}
