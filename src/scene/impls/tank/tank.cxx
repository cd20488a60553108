/* Hydrostatic tank (Adami, Hu & Adams 2012; docs/validation.md): water of depth H at rest in a tank
   L wide, walls of several layers on the bottom and sides, initial pressure rho0 g (H - y). */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENETANK
 * @brief RIFTSCENETANK - "tank": the hydrostatic tank (Adami, Hu & Adams 2012), water of depth H at rest in a tank of
 * width L.
 *
 * It builds water on a lattice of spacing dp = H/nh (h/dp 1.5) with the hydrostatic start p0 = rho0 g (H - y), and
 * wall particles of RiftGetNumLayers() layers on the bottom and both sides up to the wall height.  Modules: water
 * (rho0 1000 kg/m^3, c0 = 10 sqrt(g H)), wall, gravity.  The water must stay at rest and hydrostatic.
 *
 * @par Options Database Keys
 * - `-rift_tank_length <2>` - tank width L (m)
 * - `-rift_tank_height <1>` - wall height (m), at least H
 * - `-rift_tank_depth <0.9>` - water depth H (m)
 * - `-rift_tank_nh <40>` - particles over the depth, H/dp (at least 2)
 * - `-rift_tank_g <9.81>` - magnitude of gravity (m/s^2)
 * - `-rift_tank_tmax <1>` - default final time (s)
 *
 * @par Level
 * beginner
 *
 * @par Tutorial
 * tutorials/ex1_tank.cxx
 *
 * @see RIFTSCENEDAMBREAK, RIFTPHYSICSWATER, RIFTPHYSICSWALL, RiftSetSceneType()
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Tank(Rift rift)
{
  PetscReal L = 2.0, Ht = 1.0, H = 0.9, gmag = 9.81, c0 = 0, tmax = 1.0;
  PetscInt  nh = 40;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift tank scene (hydrostatic)", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_tank_length", "Tank width L", "RIFTSCENETANK", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_tank_height", "Tank wall height", "RIFTSCENETANK", Ht, &Ht, NULL));
  PetscCall(PetscOptionsReal("-rift_tank_depth", "Water depth H", "RIFTSCENETANK", H, &H, NULL));
  PetscCall(PetscOptionsInt("-rift_tank_nh", "Particles over the water depth (H/dp)", "RIFTSCENETANK", nh, &nh, NULL));
  PetscCall(PetscOptionsReal("-rift_tank_g", "Magnitude of gravity", "RIFTSCENETANK", gmag, &gmag, NULL));
  PetscCall(PetscOptionsReal("-rift_tank_tmax", "Default final time", "RIFTSCENETANK", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(L > 0 && Ht > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Tank length %g, height %g and water depth %g must be positive", (double)L, (double)Ht, (double)H);
  PetscCheck(H <= Ht, comm, PETSC_ERR_ARG_OUTOFRANGE, "Water depth %g exceeds the tank height %g: the water would not fit; lower -rift_tank_depth or raise -rift_tank_height", (double)H, (double)Ht);
  PetscCheck(nh >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tank_nh %" PetscInt_FMT " must be at least 2", nh);
  PetscCheck(gmag > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tank_g %g must be positive", (double)gmag);

  const PetscReal dp0 = H / nh, g[2] = {0, -gmag};
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, 1.5));
  PetscCall(RiftSetGravity(rift, g));
  if (c0 <= 0) c0 = 10.0 * std::sqrt(gmag * H); /* docs/physics.md §4: c0 >= 10 max speed, c0^2 >= 100 max P/rho0 */
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, c0));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWALL));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));

  PetscReal dp, h;
  PetscInt  nl;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetNumLayers(rift, &nl));
  /* headroom of half a wall height above the walls, and open faces but the floor's; the side faces are the walls'
     outer surfaces, so what leaves beside a wall crossed it (docs/boundaries.md) */
  const PetscReal margin = (nl + 2) * dp, lo[2] = {-nl * dp, -margin}, hi[2] = {L + nl * dp, 1.5 * Ht + margin};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMIN, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMAX, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_YMAX, PETSC_TRUE));
  {
    const PetscReal wlo[2] = {0, 0}, whi[2] = {L, H};
    PetscInt        nx = (PetscInt)std::floor(L / dp + 1e-9), ny = (PetscInt)std::floor(H / dp + 1e-9);
    std::vector<PetscReal> x, p0;
    for (PetscInt j = 0; j < ny; j++)
      for (PetscInt i = 0; i < nx; i++) {
        const PetscReal y = wlo[1] + (j + 0.5) * dp;
        x.push_back(wlo[0] + (i + 0.5) * dp);
        x.push_back(y);
        p0.push_back(1000.0 * gmag * (H - y)); /* hydrostatic start (scene density 1000) */
      }
    (void)whi;
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, nx * ny, x.data(), NULL, p0.data()));
  }
  {
    const PetscReal blo[2] = {0, 0}, bhi[2] = {L, Ht};
    PetscCall(RiftAddWallLayers(rift, blo, bhi, nl, 1 | 2 | 4, NULL));
  }
  PetscFunctionReturn(0);
}
