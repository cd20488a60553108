/* A pile of broken blocks falling onto a fixed floor and settling (stability case): nbx x nby
   square blocks of nb x nb particles, each its own body (kernel-bonded inside, contact between
   blocks), stacked with gaps and staggered so they topple; every -rift_blocks_rubble-th block is
   rubble instead (each particle its own body: a loose disc moved by contact and gravity only, as a
   broken DP particle).  The floor is a fixed body (motion group 1) between two fixed side walls.
   The default contact stiffness (-rift_blocks_kn, in units of E/dp) makes the contact limit
   cdt sqrt(m/(k_n A)) the binding time-step limit. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENEBLOCKS
 * @brief RIFTSCENEBLOCKS - "blocks": a pile of blocks falling onto a fixed floor and settling, the stability case of
 * contact.
 *
 * nx x ny square blocks of n x n particles, each its own body (kernel-bonded inside, contact between blocks), stacked
 * with gaps and staggered so they topple; every rubble-th block is rubble instead (each particle its own body, moved by
 * contact and gravity only, as a broken particle).  The floor and two side walls are one fixed body (motion group 1).
 * h/dp 1.3; rho 2000 kg/m^3, E 1 MPa, nu 0.3, no failure; the default contact stiffness (in units of E/dp) makes the
 * contact limit of the time step bind.  Modules: rock, contact, gravity.
 *
 * @par Options Database Keys
 * - `-rift_blocks_dp <0.01>` - particle spacing (m)
 * - `-rift_blocks_n <6>` - particles along a block side
 * - `-rift_blocks_nx <3>` - blocks per row
 * - `-rift_blocks_ny <3>` - rows of blocks
 * - `-rift_blocks_rubble <3>` - every this-many-th block is rubble (0: none)
 * - `-rift_blocks_gap <0.5>` - gap between blocks in units of the block size (at least 0.1)
 * - `-rift_blocks_kn <5>` - contact stiffness k_n in units of E/dp
 * - `-rift_blocks_friction <30>` - contact friction angle (degrees)
 * - `-rift_blocks_g <9.81>` - gravity (m/s^2)
 * - `-rift_blocks_tmax <1.5>` - default final time (s)
 *
 * @par Level
 * advanced
 *
 * @par Tutorial
 * none: the tests stability_blocks, ranks_blocks_contact_1to3 and restart_blocks_1_to_3_ranks
 *
 * @see RIFTPHYSICSCONTACT, RiftSetBody(), RIFTSCENERINGS
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Blocks(Rift rift)
{
  PetscReal        dp = 0.01, hfac = 1.3, knf = 5.0, gap = 0.5, g = 9.81, tmax = 1.5, fric = 30;
  PetscInt         nb = 6, nbx = 3, nby = 3, rubble = 3, nwall = 2;
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m    = {2000.0, 1e6, 0.3, 0, 0, 0, 1.0};

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift falling blocks scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_blocks_dp", "Particle spacing (m)", "RIFTSCENEBLOCKS", dp, &dp, NULL));
  PetscCall(PetscOptionsInt("-rift_blocks_n", "Particles along a block side", "RIFTSCENEBLOCKS", nb, &nb, NULL));
  PetscCall(PetscOptionsInt("-rift_blocks_nx", "Blocks per row", "RIFTSCENEBLOCKS", nbx, &nbx, NULL));
  PetscCall(PetscOptionsInt("-rift_blocks_ny", "Rows of blocks", "RIFTSCENEBLOCKS", nby, &nby, NULL));
  PetscCall(PetscOptionsInt("-rift_blocks_rubble", "Every this-many-th block is rubble (one body per particle; 0: none)", "RIFTSCENEBLOCKS", rubble, &rubble, NULL));
  PetscCall(PetscOptionsReal("-rift_blocks_gap", "Gap between blocks, in units of the block size", "RIFTSCENEBLOCKS", gap, &gap, NULL));
  PetscCall(PetscOptionsReal("-rift_blocks_kn", "Contact stiffness k_n in units of E/dp", "RIFTSCENEBLOCKS", knf, &knf, NULL));
  PetscCall(PetscOptionsReal("-rift_blocks_friction", "Contact friction angle (degrees)", "RIFTSCENEBLOCKS", fric, &fric, NULL));
  PetscCall(PetscOptionsReal("-rift_blocks_g", "Gravity (m/s^2)", "RIFTSCENEBLOCKS", g, &g, NULL));
  PetscCall(PetscOptionsReal("-rift_blocks_tmax", "Default final time (s)", "RIFTSCENEBLOCKS", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(dp > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_blocks_dp %g must be positive", (double)dp);
  PetscCheck(nb >= 1 && nbx >= 1 && nby >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_blocks_n, -rift_blocks_nx and -rift_blocks_ny must be at least 1");
  PetscCheck(rubble >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_blocks_rubble %" PetscInt_FMT " must be non-negative", rubble);
  PetscCheck(gap >= 0.1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_blocks_gap %g must be at least 0.1 (blocks must not start in contact)", (double)gap);
  PetscCheck(knf > 0 && g >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_blocks_kn %g must be positive and -rift_blocks_g %g non-negative", (double)knf, (double)g);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscReal dpr, h;
  PetscCall(RiftGetSpacing(rift, &dpr, &h));
  PetscCall(RiftContactSetParameters(rift, knf * m.E / dpr, fric));
  {
    const PetscReal gv[2] = {0, -g};
    PetscCall(RiftSetGravity(rift, gv));
  }
  const PetscReal B = nb * dpr, pitch = B * (1 + gap), W = nbx * pitch + 0.5 * pitch, Ht = (nby + 1) * pitch + B;
  PetscInt        body = 0;
  { /* fixed floor and side walls: one body, motion group 1 */
    std::vector<PetscReal> x;
    const PetscInt         nx = (PetscInt)std::round(W / dpr), ny = (PetscInt)std::round(Ht / dpr);
    for (PetscInt j = 0; j < nwall; j++) {
      for (PetscInt i = -nwall; i < nx + nwall; i++) x.push_back((i + 0.5) * dpr), x.push_back(-(j + 0.5) * dpr);
      for (PetscInt i = 0; i < ny; i++) {
        x.push_back(-(j + 0.5) * dpr), x.push_back((i + 0.5) * dpr);
        x.push_back(W + (j + 0.5) * dpr), x.push_back((i + 0.5) * dpr);
      }
    }
    PetscCall(RiftSetBody(rift, body++, 1));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), NULL, NULL));
  }
  PetscInt k = 0;
  for (PetscInt r = 0; r < nby; r++)
    for (PetscInt c = 0; c < nbx; c++, k++) {
      const PetscReal x0 = 0.25 * pitch + c * pitch + (r % 2 ? 0.35 : 0.1) * B, y0 = 0.5 * B + r * pitch;
      const PetscBool rub = (PetscBool)(rubble > 0 && k % rubble == rubble - 1);
      for (PetscInt j = 0; j < nb; j++)
        for (PetscInt i = 0; i < nb; i++) {
          const PetscReal x[2] = {x0 + (i + 0.5) * dpr, y0 + (j + 0.5) * dpr};
          if (rub || (i == 0 && j == 0)) PetscCall(RiftSetBody(rift, body++, 0));
          PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, 1, x, NULL, NULL));
        }
    }
  const PetscReal lo[2] = {-nwall * dpr - 4 * h, -nwall * dpr - 4 * h}, hi[2] = {W + nwall * dpr + 4 * h, Ht + 4 * h};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscFunctionReturn(0);
}
