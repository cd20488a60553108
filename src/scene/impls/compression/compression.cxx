/* Uniaxial compression of an intact rectangular sample W x H (plane strain, per unit thickness)
   between two rigid platens: motion groups 1 (top, moving down at speed v) and 2 (bottom, moving
   up at v).  The sample spans [-W/2, W/2] x [-H/2, H/2]; each platen is nl lattice rows on top of
   (below) the sample, as wide as the sample, BONDED to it (same body, kernel interaction).

   End friction.  A bonded platen is a perfectly rough end: it clamps the sample's lateral Poisson
   expansion and makes the state near the ends triaxial.  By default (-rift_compression_ends
   smooth) the platen particles instead carry the lateral velocity of free Poisson expansion,
   v_x = nu/(1 - nu) eps_dot x (plane strain, eps_dot = 2v/H), so the elastic state is homogeneous
   uniaxial stress: frictionless ends, and the apparent modulus is the plane-strain modulus
   E/(1 - nu^2) exactly in the limit.  -rift_compression_ends rough keeps v_x = 0 (fully rough
   ends).  The sample starts with the homogeneous velocity field of the loading (no start-up shock).

   Failure: Mohr-Coulomb with tension cut-off (docs/physics.md §2).  Under uniaxial compression in
   plane strain sigma1 = sigma_xx = 0, sigma3 = sigma_yy (sigma_zz = nu sigma_yy lies between), so
   the predicted UCS is 2 c cos(phi) / (1 - sin(phi)).  Platen particles (groups > 0) never fail.
   Material: the rock module's defaults (-rift_rock_* override).  Artificial stress is off by
   default here for the reason given in the disc scene (-rift_rock_artificial_stress overrides). */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <vector>

static const char *const CompressionEnds[] = {"smooth", "rough", "RiftCompressionEnds", "RIFT_COMPRESSION_", NULL};

/**
 * @def RIFTSCENECOMPRESSION
 * @brief RIFTSCENECOMPRESSION - "compression": uniaxial compression of an intact rectangular sample W x H (plane
 * strain) between two rigid platens.
 *
 * The platens are nl lattice rows above and below the sample, as wide as it and bonded to it (one body): motion group 1
 * (top) moves down and group 2 (bottom) up at v.  With smooth ends (the default) the platens carry the lateral velocity
 * of free Poisson expansion, so the elastic state is homogeneous uniaxial stress and the apparent modulus is E/(1 -
 * nu^2); rough ends clamp it.  The sample starts with the homogeneous velocity field of the loading.  Failure is
 * Mohr-Coulomb with tension cut-off: the predicted UCS is 2 c cos(phi)/(1 - sin(phi)).  dp = W/n, h/dp 1.3; the rock
 * module's default material, no artificial stress.  Modules: rock, contact (for the broken particles).  The file's
 * comment gives the derivations.
 *
 * @par Options Database Keys
 * - `-rift_compression_width <0.025>` - sample width W (m)
 * - `-rift_compression_height <0.05>` - sample height H (m)
 * - `-rift_compression_n <20>` - resolution W/dp (at least 4)
 * - `-rift_compression_speed <0.1>` - speed of each platen v (m/s)
 * - `-rift_compression_ends <smooth>` - platen ends: smooth or rough
 * - `-rift_compression_platen_layers <3>` - particle layers of each platen (covering the kernel support)
 * - `-rift_compression_tmax <-1>` - default final time (s; negative: twice the time to the predicted UCS)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex8_compression.cxx
 *
 * @see RIFTSCENEDISC, RIFTSCENEHYDROFRAC, RiftRockGetReaction(), RiftRockSetMaterial()
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Compression(Rift rift)
{
  PetscReal W = 0.025, H = 0.05, v = 0.1, hfac = 1.3, tmax = -1;
  PetscInt  n = 20, nl = 3, ends = 0;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m = {2650.0, 6e9, 0.2, 10e6, 3e6, 35.0, 1.0}; /* the rock module's defaults */

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift uniaxial compression scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_compression_width", "Sample width W (m)", "RIFTSCENECOMPRESSION", W, &W, NULL));
  PetscCall(PetscOptionsReal("-rift_compression_height", "Sample height H (m)", "RIFTSCENECOMPRESSION", H, &H, NULL));
  PetscCall(PetscOptionsInt("-rift_compression_n", "Resolution W/dp", "RIFTSCENECOMPRESSION", n, &n, NULL));
  PetscCall(PetscOptionsReal("-rift_compression_speed", "Speed of each platen v (m/s)", "RIFTSCENECOMPRESSION", v, &v, NULL));
  PetscCall(PetscOptionsEList("-rift_compression_ends", "Platen ends: smooth (lateral Poisson velocity, frictionless) or rough (clamped)", "RIFTSCENECOMPRESSION", CompressionEnds, 2, CompressionEnds[ends], &ends, NULL));
  PetscCall(PetscOptionsInt("-rift_compression_platen_layers", "Particle layers of each platen (>= support/dp)", "RIFTSCENECOMPRESSION", nl, &nl, NULL));
  PetscCall(PetscOptionsReal("-rift_compression_tmax", "Default final time (s; negative: twice the time to the predicted UCS)", "RIFTSCENECOMPRESSION", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(W > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Sample width %g and height %g must be positive (m)", (double)W, (double)H);
  PetscCheck(n >= 4, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_compression_n %" PetscInt_FMT " must be at least 4 (particles across the width)", n);
  PetscCheck(v > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_compression_speed %g must be positive (m/s)", (double)v);
  PetscCheck(nl >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_compression_platen_layers %" PetscInt_FMT " must be positive", nl);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, W / n, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT)); /* broken particles (DP) move by contact (docs/physics.md §3) */
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetArtificialStress(rift, 0.0)); /* this scene's default -rift_rock_artificial_stress (see the disc scene) */
  RiftRockMaterial mo; /* with the -rift_rock_* options */
  PetscCall(RiftRockGetMaterial(rift, &mo));
  PetscReal dp, h, nu = mo.nu;
  PetscCall(RiftGetSpacing(rift, &dp, &h)); /* -rift_dp may override W/n */
  PetscCheck(nl * dp >= 2 * h - 1e-12 * dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_compression_platen_layers %" PetscInt_FMT " is thinner than the kernel support 2h = %g dp", nl, (double)(2 * h / dp));
  if (tmax < 0) {
    const PetscReal E = mo.E, c = mo.cohesion, phi = mo.friction, K = mo.strength_reduction;
    const PetscReal s = std::sin(phi * M_PI / 180), ucs = 2 * c / K * std::cos(phi * M_PI / 180) / (1 - s), eps = ucs * (1 - nu * nu) / E;
    tmax = 2.0 * eps * H / (2 * v);
  }
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  {
    const PetscReal lo[2] = {-W - 4 * h, -H / 2 - (nl + 4) * dp - 4 * h}, hi[2] = {W + 4 * h, H / 2 + (nl + 4) * dp + 4 * h};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }
  const PetscInt         nx = (PetscInt)std::floor(W / dp + 0.5), ny = (PetscInt)std::floor(H / dp + 1e-9);
  const PetscReal        erate = 2 * v / (ny * dp), nups = ends == 0 ? nu / (1 - nu) : 0; /* plane-strain Poisson ratio of the lateral expansion */
  std::vector<PetscReal> x[3], vel[3];                                                     /* sample, top platen, bottom platen */
  for (PetscInt j = -nl; j < ny + nl; j++)
    for (PetscInt i = 0; i < nx; i++) {
      const PetscReal xx = -0.5 * nx * dp + (i + 0.5) * dp, yy = -0.5 * ny * dp + (j + 0.5) * dp;
      const PetscInt  g  = j < 0 ? 2 : (j >= ny ? 1 : 0);
      x[g].push_back(xx), x[g].push_back(yy);
      if (g == 0) vel[g].push_back(nups * erate * xx), vel[g].push_back(-erate * yy); /* the platens' lateral rate: no start-up shock */
      else vel[g].push_back(nups * erate * xx), vel[g].push_back(g == 1 ? -v : v);
    }
  for (PetscInt g = 0; g < 3; g++) { /* one body: the platens are bonded to the sample */
    PetscCall(RiftSetBody(rift, 0, g));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x[g].size() / 2), x[g].data(), vel[g].data(), NULL));
  }
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscFunctionReturn(0);
}
