/* An elastic plate clamped at both ends under a still water column (issue 5; the coupling check of
   docs/physics.md §5): a rock plate of span L and thickness t, continued over `clamp` beyond each end by
   fixed rock of the same body (motion group 1), carries a water column of depth H held between
   Adami walls that stand on the clamps.  Gravity rises smoothly from 0 over `ramp` seconds, so the
   plate settles quasi-statically; the midspan deflection is then w = q L^4 / (384 D) with
   q = rho_w g H + rho_s g t and D = E t^3 / (12 (1 - nu^2)) (plane strain). */
#include <rift/private/riftimpl.h>
#include <cmath>

typedef struct {
  PetscReal g, ramp;
} WPCtx;

static PetscErrorCode WPGravity(PetscReal t, PetscReal g[], void *ctx)
{
  const WPCtx *c = (const WPCtx *)ctx;
  PetscFunctionBegin;
  g[0] = 0;
  g[1] = -c->g * (t < c->ramp ? 0.5 * (1 - std::cos(M_PI * t / c->ramp)) : 1.0);
  PetscFunctionReturn(0);
}

static PetscErrorCode WPDestroy(void **ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

/**
 * @def RIFTSCENEWATERPLATE
 * @brief RIFTSCENEWATERPLATE - "waterplate": an elastic plate clamped at both ends under a still water column, the
 * coupling check of docs/physics.md §5.
 *
 * A rock plate of span L and thickness t, continued over `clamp` beyond each end by fixed rock of the same body (motion
 * group 1), carries a water column of depth H held between Adami walls that stand on the clamps.  Gravity rises
 * smoothly from 0 to 9.81 m/s^2 over `ramp` seconds (RiftSetGravityFunction()), so the plate settles quasi-statically
 * to the midspan deflection w = q L^4/(384 D), q = rho_w g H + rho_s g t, D = E t^3/(12 (1 - nu^2)) (plane strain).
 * dp = t/nt, h/dp 1.3; rock rho 2000 kg/m^3, E 100 MPa, nu 0.3, no failure, no artificial stress; water c0 =
 * 10 sqrt(g H).  Modules: water and wall (with H > 0), rock, gravity, and so coupling.
 *
 * @par Options Database Keys
 * - `-rift_waterplate_span <1>` - free span L (m)
 * - `-rift_waterplate_thickness <0.1>` - plate thickness t (m)
 * - `-rift_waterplate_depth <1>` - water depth H (m; 0: a dry plate under its own weight)
 * - `-rift_waterplate_clamp <0.2>` - clamped length beyond each end (m)
 * - `-rift_waterplate_nt <5>` - particles through the thickness, t/dp (at least 3)
 * - `-rift_waterplate_ramp <0.3>` - time over which gravity rises from 0 to g (s), below tmax
 * - `-rift_waterplate_tmax <0.6>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex9_waterplate.cxx
 *
 * @see RIFTSCENEPLATE, RIFTPHYSICSCOUPLING
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_WaterPlate(Rift rift)
{
  PetscReal        L = 1.0, t = 0.1, H = 1.0, Lc = 0.2, gmag = 9.81, ramp = 0.3, tmax = 0.6, hfac = 1.3;
  PetscInt         nt = 5;
  RiftRockMaterial m    = {2000.0, 1e8, 0.3, 0, 0, 30.0, 1.0};
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  WPCtx           *ctx;

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift plate under water scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_waterplate_span", "Free span L of the plate", "RIFTSCENEWATERPLATE", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_waterplate_thickness", "Plate thickness t", "RIFTSCENEWATERPLATE", t, &t, NULL));
  PetscCall(PetscOptionsReal("-rift_waterplate_depth", "Water depth H", "RIFTSCENEWATERPLATE", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_waterplate_clamp", "Clamped length beyond each end", "RIFTSCENEWATERPLATE", Lc, &Lc, NULL));
  PetscCall(PetscOptionsInt("-rift_waterplate_nt", "Particles through the thickness (t/dp)", "RIFTSCENEWATERPLATE", nt, &nt, NULL));
  PetscCall(PetscOptionsReal("-rift_waterplate_ramp", "Time over which gravity rises from 0 to g", "RIFTSCENEWATERPLATE", ramp, &ramp, NULL));
  PetscCall(PetscOptionsReal("-rift_waterplate_tmax", "Default final time", "RIFTSCENEWATERPLATE", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(L > 0 && t > 0 && H >= 0 && Lc > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Span %g, thickness %g and clamp %g must be positive, the water depth %g non-negative (0: a dry plate under its own weight)", (double)L, (double)t, (double)Lc, (double)H);
  PetscCheck(nt >= 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_waterplate_nt %" PetscInt_FMT " must be at least 3", nt);
  PetscCheck(ramp >= 0 && ramp < tmax, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_waterplate_ramp %g must lie in [0, tmax = %g)", (double)ramp, (double)tmax);

  const PetscReal dp0 = t / nt;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, hfac));
  if (H > 0) {
    PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
    PetscCall(RiftWaterSetReference(rift, 1000.0, 10.0 * std::sqrt(gmag * H)));
    PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWALL));
  }
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftRockSetArtificialStress(rift, 0.0)); /* a stress measurement (docs/rock.md, Artificial stress) */
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscCall(PetscNew(&ctx));
  ctx->g = gmag, ctx->ramp = ramp;
  PetscCall(RiftSetGravityFunction(rift, WPGravity, ctx, WPDestroy));

  PetscReal dp, h;
  PetscInt  nl;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetNumLayers(rift, &nl));
  const PetscReal lo[2] = {-Lc - 2 * h, -t - 0.5 * L}, hi[2] = {L + Lc + 2 * h, H + (nl + 2) * dp};
  PetscCall(RiftSetDomain(rift, lo, hi));
  if (H > 0) { /* water on the plate, between the walls at x = 0 and L */
    const PetscReal wlo[2] = {0, 0}, whi[2] = {L, H};
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_WATER, wlo, whi, NULL));
  }
  if (H > 0) { /* walls: nl layers left of x = 0 and right of x = L, from the plate up */
    const PetscReal blo[2] = {0, 0}, bhi[2] = {L, H + nl * dp};
    PetscCall(RiftAddWallLayers(rift, blo, bhi, nl, 1 | 2, NULL));
  }
  { /* the plate (free) and its clamps (fixed), one body */
    const PetscReal plo[2] = {0, -t}, phi[2] = {L, 0}, c1lo[2] = {-Lc, -t}, c1hi[2] = {0, 0}, c2lo[2] = {L, -t}, c2hi[2] = {L + Lc, 0};
    PetscCall(RiftSetBody(rift, 0, 0));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, plo, phi, NULL));
    PetscCall(RiftSetBody(rift, 0, 1));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, c1lo, c1hi, NULL));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, c2lo, c2hi, NULL));
    PetscCall(RiftRockAddClampFace(rift, 1, 0, -0.5 * dp)); /* -rift_rock_clamp_mirror: through the held columns */
    PetscCall(RiftRockAddClampFace(rift, 1, 0, L + 0.5 * dp));
  }
  PetscFunctionReturn(0);
}
