/* Periodic channel: a water layer of depth H on a floor of wall particles, periodic in x, flowing
   along the channel at u0.  On a free-slip floor the layer translates unchanged (Galilean
   invariance): uniform velocity u0, hydrostatic pressure; both hold next to the periodic faces
   only if the periodic images are right.  A body force gx along the channel is an option (the
   Fourtakas diffusion and the Adami wall then see a tangential hydrostatic part that is not there:
   use -rift_water_diffusion molteni with it).  Used by the MPI and periodic tests. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENECHANNEL
 * @brief RIFTSCENECHANNEL - "channel": a water layer of depth H on a floor of wall particles, periodic in x, flowing
 * along the channel at u0.
 *
 * On a free-slip floor the layer translates unchanged (Galilean invariance: uniform velocity, hydrostatic pressure),
 * which holds next to the periodic faces only if the periodic images are right; the MPI and periodic tests use it.
 * The period is a whole number of lattice columns (dp = H/nh, h/dp 1.5).  A body force gx along the channel is an
 * option (use -rift_water_diffusion molteni with it: the Fourtakas diffusion and the Adami wall then see a tangential
 * hydrostatic part that is not there).  Modules: water (c0 = 10 max(sqrt(g H), |u0| + |gx| tmax)), wall, gravity.
 *
 * @par Options Database Keys
 * - `-rift_channel_length <1>` - channel length L, the period (m)
 * - `-rift_channel_depth <0.5>` - water depth H (m)
 * - `-rift_channel_nh <20>` - particles over the depth, H/dp (at least 2)
 * - `-rift_channel_g <9.81>` - magnitude of gravity (m/s^2)
 * - `-rift_channel_u0 <0.5>` - initial velocity along the channel (m/s)
 * - `-rift_channel_gx <0>` - body force along the channel (m/s^2)
 * - `-rift_channel_tmax <1>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex4_channel.cxx
 *
 * @see RiftSetPeriodic(), RIFTSCENETANK
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Channel(Rift rift)
{
  PetscReal L = 1.0, H = 0.5, gmag = 9.81, gx = 0.0, u0 = 0.5, tmax = 1.0;
  PetscInt  nh = 20;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift channel scene (periodic in x)", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_channel_length", "Channel length L (the period)", "RIFTSCENECHANNEL", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_channel_depth", "Water depth H", "RIFTSCENECHANNEL", H, &H, NULL));
  PetscCall(PetscOptionsInt("-rift_channel_nh", "Particles over the depth (H/dp)", "RIFTSCENECHANNEL", nh, &nh, NULL));
  PetscCall(PetscOptionsReal("-rift_channel_g", "Magnitude of gravity", "RIFTSCENECHANNEL", gmag, &gmag, NULL));
  PetscCall(PetscOptionsReal("-rift_channel_u0", "Initial velocity along the channel (m/s)", "RIFTSCENECHANNEL", u0, &u0, NULL));
  PetscCall(PetscOptionsReal("-rift_channel_gx", "Body force along the channel (m/s^2)", "RIFTSCENECHANNEL", gx, &gx, NULL));
  PetscCall(PetscOptionsReal("-rift_channel_tmax", "Default final time", "RIFTSCENECHANNEL", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(L > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Channel length %g and depth %g must be positive", (double)L, (double)H);
  PetscCheck(nh >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_channel_nh %" PetscInt_FMT " must be at least 2", nh);
  PetscCheck(gmag > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_channel_g %g must be positive", (double)gmag);

  const PetscReal dp0 = H / nh, g[2] = {gx, -gmag};
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, 1.5));
  PetscCall(RiftSetGravity(rift, g));
  /* docs/physics.md §4: c0 >= 10 x the largest speed (gx tmax here) and >= 10 sqrt(g H) */
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 10.0 * PetscMax(std::sqrt(gmag * H), PetscAbsReal(u0) + PetscAbsReal(gx) * tmax)));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWALL));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));

  PetscReal dp, h;
  PetscInt  nl;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetNumLayers(rift, &nl));
  const PetscInt  nx = (PetscInt)std::floor(L / dp + 1e-9);
  const PetscReal Lp = nx * dp; /* the period holds a whole number of lattice columns */
  const PetscReal margin = (nl + 2) * dp, lo[2] = {0, -margin}, hi[2] = {Lp, H + margin + 0.5 * H};
  const PetscBool per[2] = {PETSC_TRUE, PETSC_FALSE};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetPeriodic(rift, per));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_YMAX, PETSC_TRUE)); /* a splash leaves above the headroom (docs/boundaries.md) */
  {
    const PetscReal wlo[2] = {0, 0}, whi[2] = {Lp, H};
    const PetscInt  ny = (PetscInt)std::floor(H / dp + 1e-9);
    std::vector<PetscReal> x, v, p0;
    for (PetscInt j = 0; j < ny; j++)
      for (PetscInt i = 0; i < nx; i++) {
        const PetscReal y = wlo[1] + (j + 0.5) * dp;
        x.push_back(wlo[0] + (i + 0.5) * dp);
        x.push_back(y);
        v.push_back(u0);
        v.push_back(0.0);
        p0.push_back(1000.0 * gmag * (H - y));
      }
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, nx * ny, x.data(), v.data(), p0.data()));
    PetscCall(RiftAddWallLayers(rift, wlo, whi, nl, 4, NULL)); /* floor only: bit 2 = low face in y */
  }
  PetscFunctionReturn(0);
}
