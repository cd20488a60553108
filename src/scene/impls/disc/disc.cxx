/* Brazilian disc (docs/validation.md): a disc of diameter D (plane strain, per unit thickness) loaded
   across its vertical diameter by two flat rigid platens, motion groups 1 (top, moving down at
   speed v) and 2 (bottom, moving up at v).

   Geometry.  Particles sit on a square lattice (i dp, j dp) inside the circle, so a particle row
   lies on each diameter (the stress is sampled there).  The platens are BONDED to the disc (same
   body, kernel interaction: no slip, no separation) over flat loading faces of half-width
   b = R sin(alpha) at |y| = R cos(alpha): lattice rows above the flat and |x| <= b belong to the
   platen, rock below it (a "flattened Brazilian disc", Wang et al. 2004).  Bonding was chosen over
   contact because the penalty contact of docs/physics.md §3 (k_n = 0.2 GPa/m, force k_n U_n dp) is
   some 10^4 times softer than the rock: a contact platen would carry the load through
   overlaps of the order of the disc itself.  A flat of small alpha spreads the load over an arc,
   which lowers the centre tension by the factor (sin 2alpha - alpha)/alpha of Hondros (1959)
   (2.6 % at the default 8 degrees) and keeps the rock under the flat from crushing.  Platen
   particles (groups > 0) never fail (rock.cxx).

   Loading is quasi-static: the tutorial prints the loading time in units of the wave transit
   D/c (c = sqrt((K + 4G/3)/rho), docs/physics.md §2); the rock starts with the homogeneous velocity
   v_y = -v y / y_flat, which meets the platens' velocity and avoids the start-up shock.
   Material: the rock module's defaults (RiftRockSetMaterial below; -rift_rock_* override).

   Artificial stress (docs/physics.md §2) is OFF by default in this scene (-rift_rock_artificial_stress
   0.3 turns it back on): with epsilon = 0.3 the stress on the diameters develops a particle-scale
   checkerboard of several sigma0 under the biaxial tension-compression of the disc (measured: the
   sxx profile off by 240-290 %), while without it the field is within ~1 % of elasticity and the
   tensile strains before failure (R_t/E ~ 5e-4) are far too small for the tensile instability. */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <vector>

/**
 * @def RIFTSCENEDISC
 * @brief RIFTSCENEDISC - "disc": the Brazilian disc, a disc of diameter D (plane strain) loaded across its vertical
 * diameter by two flat rigid platens.
 *
 * The particles sit on a square lattice inside the circle (a particle row on each diameter).  The platens (motion
 * groups 1 top, moving down, and 2 bottom, moving up, at v) are bonded to the disc over flat loading faces of half-width
 * R sin(alpha) (a flattened Brazilian disc): contact would be far softer than the rock.  The rock starts with the
 * homogeneous velocity field v_y = -v y / y_flat.  dp = D/n, h/dp 1.3; the rock module's default material, no
 * artificial stress (with it the stress on the diameters develops a particle-scale checkerboard).  Modules: rock,
 * contact.  The file's comment gives the reasoning.
 *
 * @par Options Database Keys
 * - `-rift_disc_diameter <0.05>` - disc diameter D (m)
 * - `-rift_disc_n <40>` - resolution D/dp (at least 10)
 * - `-rift_disc_speed <0.04>` - speed of each platen v (m/s)
 * - `-rift_disc_flat_angle <8>` - half-angle alpha of the bonded loading flats (degrees), in (0, 30]
 * - `-rift_disc_platen_layers <3>` - particle layers of each platen (covering the kernel support)
 * - `-rift_disc_tmax <-1>` - default final time (s; negative: from an estimate of the failure displacement)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex6_disc.cxx
 *
 * @see RIFTSCENECOMPRESSION, RiftRockGetReaction()
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Disc(Rift rift)
{
  PetscReal D = 0.05, v = 0.04, alpha = 8.0, hfac = 1.3, tmax = -1;
  PetscInt  n = 40, nl = 3;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m = {2650.0, 6e9, 0.2, 10e6, 3e6, 35.0, 1.0}; /* the rock module's defaults */

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift Brazilian disc scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_disc_diameter", "Disc diameter D (m)", "RIFTSCENEDISC", D, &D, NULL));
  PetscCall(PetscOptionsInt("-rift_disc_n", "Resolution D/dp", "RIFTSCENEDISC", n, &n, NULL));
  PetscCall(PetscOptionsReal("-rift_disc_speed", "Speed of each platen v (m/s)", "RIFTSCENEDISC", v, &v, NULL));
  PetscCall(PetscOptionsReal("-rift_disc_flat_angle", "Half-angle alpha of the bonded loading flats (degrees)", "RIFTSCENEDISC", alpha, &alpha, NULL));
  PetscCall(PetscOptionsInt("-rift_disc_platen_layers", "Particle layers of each platen (>= support/dp)", "RIFTSCENEDISC", nl, &nl, NULL));
  PetscCall(PetscOptionsReal("-rift_disc_tmax", "Default final time (s; negative: from an estimate of the failure displacement)", "RIFTSCENEDISC", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(D > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_diameter %g must be positive (m)", (double)D);
  PetscCheck(n >= 10, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_n %" PetscInt_FMT " must be at least 10 (particles across the diameter)", n);
  PetscCheck(v > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_speed %g must be positive (m/s)", (double)v);
  PetscCheck(alpha > 0 && alpha <= 30, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_flat_angle %g must lie in (0, 30] degrees", (double)alpha);
  PetscCheck(nl >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_platen_layers %" PetscInt_FMT " must be positive", nl);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, D / n, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT)); /* broken particles (DP) move by contact (docs/physics.md §3) */
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetArtificialStress(rift, 0.0)); /* the default -rift_rock_artificial_stress of this scene (see above) */
  PetscReal dp, h;
  PetscCall(RiftGetSpacing(rift, &dp, &h)); /* -rift_dp may override D/n */
  PetscCheck(nl * dp >= 2 * h - 1e-12 * dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_disc_platen_layers %" PetscInt_FMT " is thinner than the kernel support 2h = %g dp", nl, (double)(2 * h / dp));
  const PetscReal R = 0.5 * D, ca = std::cos(alpha * M_PI / 180), yf = R * ca, b = R * std::sin(alpha * M_PI / 180);
  PetscCheck(b >= dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "Loading flat half-width R sin(alpha) = %g is below dp = %g: raise -rift_disc_flat_angle or -rift_disc_n", (double)b, (double)dp);
  if (tmax < 0) { /* each platen moves ~3 x the estimated displacement at failure, P_f ~ R_t pi D/2, delta ~ 4 P_f (1 - nu^2)/E */
    RiftRockMaterial mo; /* with the -rift_rock_* options */
    PetscCall(RiftRockGetMaterial(rift, &mo));
    const PetscReal E = mo.E, nu = mo.nu, Rt = mo.tensile;
    tmax = 3.0 * 4.0 * Rt * M_PI * D / 2 * (1 - nu * nu) / E / (2 * v);
  }
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  {
    const PetscReal lo[2] = {-2 * R - 4 * h, -2 * R - 4 * h}, hi[2] = {2 * R + 4 * h, 2 * R + 4 * h};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }
  const PetscInt         N = (PetscInt)std::ceil(R / dp + 1e-9), jf = (PetscInt)std::floor(yf / dp + 1e-9);
  std::vector<PetscReal> x[3], vel[3]; /* rock, top platen, bottom platen */
  for (PetscInt j = -N; j <= N; j++)
    for (PetscInt i = -N; i <= N; i++) {
      const PetscReal xx = i * dp, yy = j * dp;
      if (xx * xx + yy * yy > R * R * (1 + 1e-12) || PetscAbsInt(j) > jf) continue;
      x[0].push_back(xx), x[0].push_back(yy);
      vel[0].push_back(0), vel[0].push_back(-v * yy / (jf * dp));
    }
  for (PetscInt k = 1; k <= nl; k++)
    for (PetscInt i = -N; i <= N; i++) {
      const PetscReal xx = i * dp;
      if (PetscAbsReal(xx) > b * (1 + 1e-12)) continue;
      x[1].push_back(xx), x[1].push_back((jf + k) * dp), vel[1].push_back(0), vel[1].push_back(-v);
      x[2].push_back(xx), x[2].push_back(-(jf + k) * dp), vel[2].push_back(0), vel[2].push_back(v);
    }
  for (PetscInt g = 0; g < 3; g++) { /* one body: the platens are bonded to the disc */
    PetscCall(RiftSetBody(rift, 0, g));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x[g].size() / 2), x[g].data(), vel[g].data(), NULL));
  }
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscFunctionReturn(0);
}
