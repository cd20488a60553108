/* Block on an incline (docs/validation.md): an elastic block (body 1, free) resting on a flat floor
   (body 0, motion group 1 = fixed) with Coulomb contact friction mu = tan(-rift_contact_friction).
   The floor stays flat and gravity is tilted by theta, g = g (sin theta, -cos theta), so the floor
   is a smooth row of particles and not a lattice staircase.  The floor particles may be denser than
   the block's (-rift_incline_floor_spacing, a fraction of dp): a bumpy lattice floor adds a
   geometric resistance to sliding.

   Loading: gravity first grows smoothly from 0 to g normal to the floor (-rift_incline_settle s, the
   block settles on its contacts without a drop), then the tilt ramps smoothly to theta over -rift_incline_ramp s (so the
   tangential springs load quasi-statically), then stays at theta.  The analytic case is a block
   released from rest: sliding iff tan theta > mu, a = g (sin theta - mu cos theta). */
#include <rift/private/riftimpl.h>
#include <cmath>

typedef struct {
  PetscReal g, theta, tsettle, tramp; /* theta in radians */
} InclineCtx;

/* gravity at time t: its magnitude ramps smoothly (1 - cos) from 0 to g over the settling time,
   normal to the floor (no drop, no bounce), then the tilt ramps smoothly from 0 to theta */
static void InclineG(const InclineCtx *c, PetscReal t, PetscReal g[2])
{
  PetscReal gm = c->g, th = c->theta;
  if (t < c->tsettle) gm *= 0.5 * (1.0 - std::cos(M_PI * t / c->tsettle)), th = 0;
  else if (t < c->tsettle + c->tramp) th *= 0.5 * (1.0 - std::cos(M_PI * (t - c->tsettle) / c->tramp));
  g[0] = gm * std::sin(th), g[1] = -gm * std::cos(th);
}

/* gravity at every right-hand side (so a restart sees the same g(t)) */
static PetscErrorCode InclineGravity(PetscReal t, PetscReal g[], void *ctx)
{
  PetscFunctionBegin;
  InclineG((const InclineCtx *)ctx, t, g);
  PetscFunctionReturn(0);
}

static PetscErrorCode InclineDestroy(void **ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

/**
 * @def RIFTSCENEINCLINE
 * @brief RIFTSCENEINCLINE - "incline": an elastic block on an incline, the check of Coulomb contact friction.
 *
 * The block (body 1, free) rests on a flat floor (body 0, motion group 1: fixed) with contact friction mu; the floor
 * stays flat and gravity is tilted by theta, g = g (sin theta, -cos theta), so the floor is a smooth row of particles
 * and not a lattice staircase (its spacing may be finer than the block's).  Gravity first grows smoothly from 0 to g
 * normal to the floor over the settling time, then the tilt ramps smoothly to theta, then stays
 * (RiftSetGravityFunction()).  A block released from rest slides iff tan theta > mu, with a = g (sin theta - mu cos
 * theta).  dp = H/nh, h/dp 1.3; rho 1000 kg/m^3, E 0.5 MPa, nu 0.45 (SPHinXsys' test_2d_sliding), no failure; k_n =
 * 0.1 E/dp.  Modules: rock, contact, gravity.
 *
 * @par Options Database Keys
 * - `-rift_incline_theta <30>` - incline angle theta (degrees), in [0, 90)
 * - `-rift_incline_mu <0.2>` - contact friction coefficient (-rift_contact_friction, in degrees, overrides)
 * - `-rift_incline_g <9.81>` - magnitude of gravity (m/s^2)
 * - `-rift_incline_length <0.2>` - block length L along the floor (m)
 * - `-rift_incline_height <0.1>` - block height H (m)
 * - `-rift_incline_nh <10>` - particles through the block height, H/dp (at least 2)
 * - `-rift_incline_floor_length <1>` - floor length (m), more than L
 * - `-rift_incline_floor_spacing <0.3>` - floor particle spacing in units of dp, in (0.1, 1]
 * - `-rift_incline_floor_layers <2>` - rows of floor particles
 * - `-rift_incline_kn <0>` - contact normal stiffness (Pa/m; 0: 0.1 E/dp; -rift_contact_kn overrides)
 * - `-rift_incline_settle <0.1>` - time with gravity normal to the floor before the tilt (s)
 * - `-rift_incline_ramp <0.1>` - duration of the tilt ramp (s)
 * - `-rift_incline_tmax <0.5>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex7_incline.cxx
 *
 * @see RIFTPHYSICSCONTACT, RiftSetGravityFunction(), RiftContactSetParameters()
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Incline(Rift rift)
{
  PetscReal        theta = 30, mu = 0.2, g = 9.81, L = 0.2, H = 0.1, hfac = 1.3, fs = 0.3, kn = 0, tsettle = 0.1, tramp = 0.1, tmax = 0.5, flen = 1.0;
  PetscInt         nh = 10, nfloor = 2;
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m    = {1000.0, 5e5, 0.45, 0, 0, 0, 1.0}; /* SPHinXsys test_2d_sliding material */
  InclineCtx      *ctx;

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift block-on-incline scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_incline_theta", "Incline angle theta (degrees; gravity is tilted, the floor stays flat)", "RIFTSCENEINCLINE", theta, &theta, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_mu", "Contact friction coefficient mu (-rift_contact_friction, in degrees, overrides)", "RIFTSCENEINCLINE", mu, &mu, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_g", "Magnitude of gravity (m/s^2)", "RIFTSCENEINCLINE", g, &g, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_length", "Block length L along the floor (m)", "RIFTSCENEINCLINE", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_height", "Block height H (m)", "RIFTSCENEINCLINE", H, &H, NULL));
  PetscCall(PetscOptionsInt("-rift_incline_nh", "Particles through the block height (H/dp)", "RIFTSCENEINCLINE", nh, &nh, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_floor_length", "Floor length (m)", "RIFTSCENEINCLINE", flen, &flen, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_floor_spacing", "Floor particle spacing in units of dp (1: the block's lattice)", "RIFTSCENEINCLINE", fs, &fs, NULL));
  PetscCall(PetscOptionsInt("-rift_incline_floor_layers", "Rows of floor particles", "RIFTSCENEINCLINE", nfloor, &nfloor, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_kn", "Contact normal stiffness (Pa/m; 0: 0.1 E/dp, -rift_contact_kn overrides)", "RIFTSCENEINCLINE", kn, &kn, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_settle", "Time with gravity normal to the floor before the tilt (s)", "RIFTSCENEINCLINE", tsettle, &tsettle, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_ramp", "Duration of the smooth tilt ramp (s)", "RIFTSCENEINCLINE", tramp, &tramp, NULL));
  PetscCall(PetscOptionsReal("-rift_incline_tmax", "Default final time (s)", "RIFTSCENEINCLINE", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(theta >= 0 && theta < 90, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_theta %g must lie in [0, 90) degrees", (double)theta);
  PetscCheck(mu >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_mu %g must be non-negative", (double)mu);
  PetscCheck(g > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_g %g must be positive", (double)g);
  PetscCheck(L > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Block length %g and height %g must be positive", (double)L, (double)H);
  PetscCheck(nh >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_nh %" PetscInt_FMT " must be at least 2", nh);
  PetscCheck(fs > 0.1 && fs <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_floor_spacing %g must lie in (0.1, 1] dp", (double)fs);
  PetscCheck(nfloor >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_floor_layers %" PetscInt_FMT " must be at least 1", nfloor);
  PetscCheck(flen > L, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_floor_length %g must exceed the block length %g", (double)flen, (double)L);
  PetscCheck(tsettle >= 0 && tramp >= 0 && tmax > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_incline_settle %g and -rift_incline_ramp %g must be non-negative, -rift_incline_tmax %g positive", (double)tsettle, (double)tramp, (double)tmax);

  const PetscReal dp = H / nh;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftContactSetParameters(rift, kn > 0 ? kn : 0.1 * m.E / dp, std::atan(mu) * 180.0 / M_PI));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  PetscReal dpr, h;
  PetscCall(RiftGetSpacing(rift, &dpr, &h)); /* -rift_dp may override */

  PetscCall(PetscNew(&ctx));
  ctx->g = g, ctx->theta = theta * M_PI / 180.0, ctx->tsettle = tsettle, ctx->tramp = tramp;
  PetscCall(RiftSetGravityFunction(rift, InclineGravity, ctx, InclineDestroy));

  /* floor: top row at y = -dp/2 (so the block's bottom row at y = dp/2 just touches it) */
  const PetscReal sf = fs * dpr, x0 = -4 * h;
  const PetscInt  nfx = (PetscInt)std::floor(flen / sf + 1e-9);
  {
    std::vector<PetscReal> x;
    for (PetscInt j = 0; j < nfloor; j++)
      for (PetscInt i = 0; i < nfx; i++) x.push_back(x0 + (i + 0.5) * sf), x.push_back(-0.5 * dpr - j * sf);
    PetscCall(RiftSetBody(rift, 0, 1));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), NULL, NULL));
  }
  /* block: lattice [0, L) x [0, H) */
  {
    const PetscReal blo[2] = {0, 0}, bhi[2] = {L, H};
    PetscCall(RiftSetBody(rift, 1, 0));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, blo, bhi, NULL));
  }
  const PetscReal lo[2] = {x0 - 4 * h, -0.5 * dpr - nfloor * sf - 4 * h}, hi[2] = {x0 + nfx * sf + 4 * h, H + 0.5 * flen};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscFunctionReturn(0);
}
