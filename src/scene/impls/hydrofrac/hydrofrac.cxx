/* Hydraulic fracturing of a rock sample with two pre-existing water-filled flaws under uniaxial
   compression (the paper's §3 case, docs/physics.md §8.1; issue 5, item 3).

   Sample W x H (default 76.2 x 152.4 mm) on the lattice of spacing dp, centred at the origin,
   between two bonded platens of nl rows (motion groups 1: top, moving down at v; 2: bottom, moving
   up at v), as in the compression scene (-rift_hydrofrac_ends smooth|rough as there).

   Flaws.  Two parallel flaws of length L, inclination beta (from the x axis), centro-symmetric
   about the sample centre: the inner tips are T1 = +B/2 d and T2 = -B/2 d with d the direction at
   angle beta + alpha, so the line joining the inner tips makes the bridge angle alpha with the flaw
   direction u and |T1 T2| = B (the bridge).  Flaw 1 runs from T1 to T1 + L u, flaw 2 from T2 to
   T2 - L u.  The lattice sites within a*dp/2 of a flaw segment (a = -rift_hydrofrac_aperture, in
   dp, default 1: one particle) are WATER particles at the pressure P (-rift_hydrofrac_pressure)
   instead of rock; the water module sets their density by the inverse Tait EOS.

   No kernel bond across a flaw.  A flaw only is a flaw if no intact rock pair on its two sides
   interacts through it.  On a lattice an inclined one-site band leaves such pairs (at 45 degrees
   the sites (i+1, j) and (i, j+1) across a single diagonal are sqrt(2) dp < 2h = 1.75 dp apart):
   every rock pair closer than the kernel support whose joining segment crosses a flaw segment has
   its site nearer the flaw line (ties: the one on the positive side) turned into water, until none
   is left.  At 45 degrees this makes the flaw the two-diagonal zigzag of the lattice (perpendicular
   thickness sqrt(2) dp).  The scene prints the water particle count.

   Material (Table 1 where given): rho 2650, nu 0.2, phi 35 deg; E, c and R_t are not in the paper
   (calibrated, see below; -rift_rock_E, -rift_rock_cohesion, -rift_rock_tensile override); contact k_n 0.2 GPa/m and
   friction 35 deg (RiftContactSetParameters); rock artificial viscosity alpha 2, beta 4 (Table 1;
   RiftRockSetViscosity, -rift_rock_alpha/-rift_rock_beta override); artificial stress 0.3, exponent 4 (the paper's; docs/rock.md explains that it
   biases loaded stress fields, which the validation scenes avoid by switching it off: here it is on
   because this is the paper's case; -rift_rock_artificial_stress 0 switches it off).
   E = 6.31 GPa, c = 25.3 MPa, R_t = 18.975 MPa: calibrated with TAO (ex10 -hf_calibrate -hf_calibrate_tie
   -hf_calibrate_E at dp = 0.8 mm, P = 4 MPa, from E 6 GPa, c 24 MPa, R_t 18 MPa, R_t/c = 0.75 kept) against the
   paper's apparent E 6.12 GPa and UCS 17.6 MPa: the best of 17 evaluations, E_app -1.2 %, UCS +3.3 %.  The UCS
   at this resolution is bimodal (about 15 or 17-20 MPa, switched by changes of the material down to 0.01 %:
   these rounded values give 15.0 MPa at P = 4 MPa), so it is matched only to that scatter (docs/hydrofrac.md,
   "Calibration with TAO").  The flawed sample fails far below the
   intact Mohr-Coulomb UCS 2c cos phi/(1 - sin phi) because the one-particle slit concentrates the tension
   at its tips, so c and R_t are well above a gypsum's.  A material set with RiftRockSetMaterial() before
   RiftSetUp() replaces these defaults (the calibration does that for each evaluation).
   Water-rock parameters of this scene (options override): RiftCouplingSetRepulsion, chi = 1e4 m^2/s^2 (the water-DP repulsion; the module's default c0^2 = 2.25e6 threw a
   water particle out of a closing crack at dp = 0.8 mm: the step fell to 1e-12 s and the water left
   [0.5, 2] rho0; 1e4 is of the order of P/rho0 = 4e3 for the flaw pressure the repulsion must hold),
   RiftWaterSetViscosity, alpha = 0.1 (artificial viscosity of the flaw water, damps the pressure waves of the
   suddenly loaded flaws; the module's default is 0.02).
   Spacing: dp 0.8 mm, h/dp 0.875 (the paper's h = 0.7 mm); the kernel support 2h = 1.75 dp reaches
   the nearest neighbour and contains the contact distance dp (both checked by the modules).
   Water: rho0 1000, c0 = max(1500 m/s, sqrt(100 P/rho0)) (docs/physics.md §4: c0^2 >= 100 P/rho0 for the
   flaw pressure, and >> 10 x the platen speed; 1500 m/s, just below the rock's 1586 m/s so the step is
   not cut; the first runs at dp = 0.8 mm, with 1000 m/s and the default chi, stopped with water outside
   [0.5, 2] rho0); -rift_water_c0 overrides.  The sample and the water
   start with the homogeneous velocity field of the loading (no start-up shock from the platens);
   the flaw pressure is applied suddenly at t = 0 (the water starts at P, the rock unstressed).
   The flaws are closed volumes: as the rock gives way to the water the flaw opens and the water
   loses most of its pressure within some ten microseconds (no pump keeps P; the tutorial prints the
   mean water pressure at the peak stress).  -rift_hydrofrac_dry leaves the flaws empty (no water
   module): the dry reference.

   -rift_hydrofrac_hold_pressure (off by default): an injection idealisation, the flaws connected to a
   pump that holds their pressure at P, as if the pore pressure were constant while the flaws open.
   After every step the density of every water particle is reset to rho(P) of the Tait EOS (a
   monitor of the scene; the particle masses do not change, so the water mass is conserved and
   the water's volume stays m/rho(P): the pressure pushes the water into the opening cracks).
   The rates of the next half kick were evaluated before the reset, so the held pressure lags by
   half a step.

   Pressurised start (issue 14 item 5; -rift_hydrofrac_prestage, on by default).  Water at P in an undeformed flaw
   of unstressed rock is not an equilibrium: against the flaw's compliance the water's bulk modulus drops its
   pressure to about a tenth of P within microseconds, so a sealed flaw hardly feels P.  The scene therefore
   runs Rift's relaxation pre-stage (docs/starts.md, docs/flaws.md) before the axial loading: the platens
   still, every particle at rest, damping on, and the pump on (the flaw water's density reset to rho(P(t)) after
   every step, P(t) ramped linearly from 0 to P over -rift_hydrofrac_prestage_ramp, default 0.2 ms, then held),
   until nothing moves (the rock around the flaws in equilibrium with P).  Failure stays on in this pre-stage
   (-rift_relax_failure, the scene's default; -rift_relax_failure 0 turns it off): with failure off the flaw
   tips of the relaxed state lie beyond the strength at P = 8 MPa, crack in the first microseconds of the
   loading, and the sealed flaws lose 13 % of P within 10 us; with failure on and the ramp, what P alone breaks
   breaks quasi-statically before the loading, refilled by the pump; above the sample's breakdown pressure
   (between 5 and 6 MPa at dp 1.6 mm with the present strengths, docs/flaws.md) the pumped cracks run and the
   pre-stage cannot come to rest (the core's error says so).  The
   loading then starts from that state: the platens at +-v and the homogeneous velocity field of the loading
   added to the relaxed one (RiftSetPreStageHook, RIFT_PRESTAGE_END).  During the loading the flaw is
   -rift_hydrofrac_flaw sealed (default: no pump, the water keeps its mass and its pressure follows the flaw's
   volume) or hold (the pump goes on: -rift_hydrofrac_hold_pressure, kept as a synonym).  The pre-stage's
   defaults are the scene's (-rift_relax_failure 1, -rift_relax_time 5e-3 s at most, -rift_relax_damping 2e4 1/s, -rift_relax_speed
   1e-2 m/s, 2 % of the platen speed: at 8 MPa the broken tip particles keep a few mm/s; -rift_relax_speed_water
   1e-2 m/s: measured in docs/flaws.md), set with RiftSetRelaxation() and friends; the -rift_relax_* options,
   read after the scene, override them, and the hook checks the result (RIFT_PRESTAGE_SETUP).  -rift_hydrofrac_prestage 0 gives the sudden start of before (the water at P at t = 0 in unstressed rock).

   Lattice jitter (-rift_hydrofrac_jitter j, in dp, default 0; -rift_hydrofrac_seed): every sample site (rock
   and water, not the platens) is moved by a uniform random amount in [-j dp, j dp] in each direction, a hash of
   the seed and the site's lattice indices (the same on any number of ranks, and the same sites are water for
   every seed: the flaws are found on the regular lattice).  An ensemble of seeds measures the scatter of the
   UCS (share/rift/hydrofrac_ensemble.py). */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <vector>

static const char *const HydrofracEnds[] = {"smooth", "rough", "RiftHydrofracEnds", "RIFT_HYDROFRAC_", NULL};
static const char *const HydrofracFlaws[] = {"sealed", "hold", "RiftHydrofracFlaw", "RIFT_HYDROFRAC_FLAW_", NULL};

PETSC_INTERN PetscErrorCode RiftWaterDensityFromPressure(RiftPhysics, PetscReal, PetscReal *);

typedef struct {
  PetscReal P, rho; /* held pressure and its Tait density (rho < 0: not yet known) */
} HoldCtx;

static PetscErrorCode HoldDestroy(void **ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

/* the pump: reset the density of every owned water particle to rho(P) (P < 0: hc->P) */
static PetscErrorCode Pump(Rift rift, HoldCtx *hc, PetscReal Pnow)
{
  TS              ts;
  Vec             X;
  PetscScalar    *x;
  const PetscInt *ph;
  PetscInt        n, bs, ro;

  PetscFunctionBegin;
  PetscReal rho = hc->rho;
  if (hc->rho < 0 || Pnow >= 0) { /* rho(P) once; a ramped pressure each time */
    rho = -1;
    for (PetscInt k = 0; k < rift->nphys; k++) {
      PetscBool w;
      PetscCall(PetscObjectTypeCompare((PetscObject)rift->phys[k], RIFTPHYSICSWATER, &w));
      if (w) PetscCall(RiftWaterDensityFromPressure(rift->phys[k], Pnow >= 0 ? Pnow : hc->P, &rho));
    }
    PetscCheck(rho > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_PLIB, "-rift_hydrofrac_flaw hold or -rift_hydrofrac_prestage: the scene has no water module");
    if (Pnow < 0) hc->rho = rho;
  }
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(TSGetSolution(ts, &X));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, NULL, NULL, &ro));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(VecGetArray(X, &x));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_WATER) x[(size_t)i * bs + ro] = rho;
  PetscCall(VecRestoreArray(X, &x));
  PetscFunctionReturn(0);
}

/* -rift_hydrofrac_flaw hold: the pump during the loading (a monitor: after every step of the event) */
static PetscErrorCode HoldPressure(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  PetscFunctionBegin;
  PetscCall(Pump(rift, (HoldCtx *)ctx, -1));
  PetscFunctionReturn(0);
}

/* the pressurised start: at rest with the pump on in the pre-stage, then the loading's velocity field */
typedef struct {
  HoldCtx   pump;
  PetscReal v, erate, nups; /* platen speed, strain rate 2 v / H, lateral factor of the smooth ends */
  PetscReal ramp;           /* the pump's pressure rises linearly from 0 to P in this time (s; 0: P at once) */
  PetscBool pre;            /* the pressurised start (else the hook only checks that no pre-stage is asked for) */
} PreCtx;

static PetscErrorCode PreStage(Rift rift, RiftPreStagePoint at, PetscBool *wait, void *ctx)
{
  PreCtx     *pc = (PreCtx *)ctx;
  TS          ts;
  Vec         X;
  PetscScalar *x;
  const PetscInt *ph;
  PetscInt    n, bs, xo, vo;

  PetscFunctionBegin;
  if (at == RIFT_PRESTAGE_SETUP) { /* the -rift_relax_* options are read: do they fit the scene's start? */
    MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
    PetscReal tr;
    PetscBool held;
    PetscCall(RiftGetRelaxationSettings(rift, &tr, NULL, NULL, NULL, NULL, &held));
    if (!pc->pre) {
      PetscCheck(tr <= 0, comm, PETSC_ERR_ARG_INCOMP, "-rift_relax_time %g asks for a pre-stage, but -rift_hydrofrac_prestage 0 (or -rift_hydrofrac_dry) starts without one: drop one of them", (double)tr);
      PetscFunctionReturn(0);
    }
    PetscCheck(tr > 0, comm, PETSC_ERR_ARG_INCOMP, "-rift_relax_time 0 switches off the pre-stage that -rift_hydrofrac_prestage (on by default) needs: give -rift_hydrofrac_prestage 0 instead");
    PetscCheck(!held, comm, PETSC_ERR_ARG_INCOMP, "-rift_relax_water held takes the water's load off the rock in the pre-stage, so the flaws would not be pressurised: drop it (or give -rift_hydrofrac_prestage 0)");
    PetscCheck(tr > pc->ramp, comm, PETSC_ERR_ARG_INCOMP, "-rift_relax_time %g ends the pre-stage before the ramp of the flaw pressure (-rift_hydrofrac_prestage_ramp %g s) is done", (double)tr, (double)pc->ramp);
    PetscFunctionReturn(0);
  }
  PetscCall(RiftGetTS(rift, &ts));
  { /* the pump: P ramped up over pc->ramp (quasi-static: no dynamic overshoot to crack the flaw tips), then held; the
       pre-stage goes on at least until the ramp is done.  END: the loading starts with the water at rho(P) */
    PetscReal t = 0;
    if (at == RIFT_PRESTAGE_STEP) PetscCall(TSGetTime(ts, &t));
    const PetscReal f = at == RIFT_PRESTAGE_END || pc->ramp <= 0 ? 1 : PetscMin(1.0, t / pc->ramp);
    PetscCall(Pump(rift, &pc->pump, f * pc->pump.P));
    if (at == RIFT_PRESTAGE_STEP) {
      *wait = (PetscBool)(f < 1);
      PetscFunctionReturn(0);
    }
  }
  PetscCall(TSGetSolution(ts, &X));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  std::vector<PetscInt> grp((size_t)n);
  PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
  PetscCall(VecGetArray(X, &x));
  for (PetscInt i = 0; i < n; i++) {
    PetscScalar *xi = x + (size_t)i * bs + xo, *vi = x + (size_t)i * bs + vo;
    if (at == RIFT_PRESTAGE_BEGIN) vi[0] = vi[1] = 0; /* the platens still, the sample and the water at rest */
    else if (grp[i] == 1 || grp[i] == 2) vi[0] = pc->nups * pc->erate * xi[0], vi[1] = grp[i] == 1 ? -pc->v : pc->v; /* as the scene sets them */
    else if (ph[i] == RIFT_PHASE_WATER || ph[i] == RIFT_PHASE_ROCK) vi[0] += pc->nups * pc->erate * xi[0], vi[1] += -pc->erate * xi[1]; /* the loading's field on the relaxed one */
  }
  PetscCall(VecRestoreArray(X, &x));
  PetscFunctionReturn(0);
}

/* a uniform number in [-1, 1) from the seed and a lattice site (splitmix64): the same on every rank */
static PetscReal Jitter(PetscInt64 seed, PetscInt i, PetscInt j, PetscInt c)
{
  uint64_t z = (uint64_t)seed * 0x9E3779B97F4A7C15ULL + ((uint64_t)(uint32_t)i << 32 | (uint32_t)j) * 0xBF58476D1CE4E5B9ULL + (uint64_t)c * 0x94D049BB133111EBULL;
  for (int r = 0; r < 2; r++) {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
  }
  return 2.0 * (PetscReal)(z >> 11) / 9007199254740992.0 - 1.0; /* 53 bits */
}

/* distance from point p to segment [a, b], and the signed distance to its line (normal n) */
static PetscReal SegDist(const PetscReal p[2], const PetscReal a[2], const PetscReal b[2])
{
  const PetscReal ux = b[0] - a[0], uy = b[1] - a[1], l2 = ux * ux + uy * uy;
  PetscReal       s = l2 > 0 ? ((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / l2 : 0;
  s = PetscMax(0.0, PetscMin(1.0, s));
  const PetscReal dx = p[0] - a[0] - s * ux, dy = p[1] - a[1] - s * uy;
  return std::sqrt(dx * dx + dy * dy);
}

static inline PetscReal Orient(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2])
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* do the segments [p, q] and [a, b] cross or touch? */
static PetscBool SegCross(const PetscReal p[2], const PetscReal q[2], const PetscReal a[2], const PetscReal b[2], PetscReal tol)
{
  const PetscReal o1 = Orient(a, b, p), o2 = Orient(a, b, q), o3 = Orient(p, q, a), o4 = Orient(p, q, b);
  return (PetscBool)(o1 * o2 <= tol && o3 * o4 <= tol);
}

/* segment-segment distance (for non-crossing segments: the least endpoint-to-segment distance) */
static PetscReal SegSegDist(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2], const PetscReal d[2])
{
  if (SegCross(a, b, c, d, 0)) return 0;
  return PetscMin(PetscMin(SegDist(a, c, d), SegDist(b, c, d)), PetscMin(SegDist(c, a, b), SegDist(d, a, b)));
}

/**
 * @def RIFTSCENEHYDROFRAC
 * @brief RIFTSCENEHYDROFRAC - "hydrofrac": hydraulic fracturing of a rock sample with two pre-existing water-filled
 * flaws under uniaxial compression (the paper's §3 case, docs/physics.md §8.1; docs/flaws.md).
 *
 * A sample W x H between two bonded platens (as RIFTSCENECOMPRESSION) holds two parallel flaws of length L,
 * inclination beta and bridge B at the bridge angle alpha; the lattice sites within aperture/2 of a flaw are water at
 * the pressure P, and sites are turned into water until no kernel bond of intact rock crosses a flaw.  By default the
 * flaws are pressurised before the loading in the relaxation pre-stage (platens still, the pump ramping P, failure on,
 * damping 2e4 1/s, at most 5 ms, end speeds 1e-2 m/s: RiftSetRelaxation() and RiftSetPreStageHook(); the -rift_relax_*
 * options override), then sealed (or held at P by the pump) while the platens load the sample.  dp 0.8 mm, h/dp 0.875;
 * rock rho 2650 kg/m^3, E 6.31 GPa, nu 0.2, c 25.3 MPa, R_t 18.975 MPa, phi 35 degrees (E, c and R_t calibrated; a
 * material set with RiftRockSetMaterial() before RiftSetUp() replaces it), rock viscosity 2/4, artificial stress 0.3,
 * contact 0.2 GPa/m and 35 degrees with 16 slots; water c0 = max(1500 m/s, sqrt(100 P/rho0)), viscosity 0.1, water-DP
 * repulsion chi 1e4 m^2/s^2.  Modules: water (unless dry), rock, contact, and so coupling.  The file's comment gives the
 * calibration and the measurements behind these values.
 *
 * @par Options Database Keys
 * - `-rift_hydrofrac_width <0.0762>` - sample width W (m)
 * - `-rift_hydrofrac_height <0.1524>` - sample height H (m)
 * - `-rift_hydrofrac_beta <45>` - flaw inclination beta from the x axis (degrees)
 * - `-rift_hydrofrac_alpha <45>` - bridge angle alpha (degrees)
 * - `-rift_hydrofrac_flaw_length <0.02>` - flaw length L (m)
 * - `-rift_hydrofrac_bridge <0.02>` - bridge length B, inner tip to inner tip (m)
 * - `-rift_hydrofrac_aperture <1>` - flaw aperture in units of dp
 * - `-rift_hydrofrac_pressure <4e6>` - water pressure P in the flaws (Pa)
 * - `-rift_hydrofrac_speed <0.5>` - speed of each platen v (m/s)
 * - `-rift_hydrofrac_ends <smooth>` - platen ends: smooth or rough
 * - `-rift_hydrofrac_platen_layers <3>` - particle layers of each platen
 * - `-rift_hydrofrac_dry <false>` - empty flaws, no water module: the dry reference
 * - `-rift_hydrofrac_flaw <sealed>` - the flaws during the loading: sealed, or hold (a pump holds P)
 * - `-rift_hydrofrac_hold_pressure <false>` - synonym of -rift_hydrofrac_flaw hold (true) or sealed (false)
 * - `-rift_hydrofrac_prestage <true>` - pressurise the flaws before the loading (false: the water at P at t = 0 in unstressed rock)
 * - `-rift_hydrofrac_prestage_ramp <2e-4>` - time over which the pre-stage ramps the flaw pressure from 0 to P (s)
 * - `-rift_hydrofrac_jitter <0>` - random displacement of the sample's lattice sites in units of dp, in [0, 0.25)
 * - `-rift_hydrofrac_seed <1>` - seed of the jitter (rank independent)
 * - `-rift_hydrofrac_tmax <-1>` - default final time (s; negative: twice the time to the intact Mohr-Coulomb UCS)
 *
 * @par Level
 * advanced
 *
 * @par Tutorial
 * tutorials/ex10_hydrofrac.cxx
 *
 * @see RIFTSCENECOMPRESSION, RiftSetRelaxation(), RiftSetPreStageHook(), RIFTPHYSICSCOUPLING
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Hydrofrac(Rift rift)
{
  PetscReal        W = 0.0762, H = 0.1524, beta = 45, alpha = 45, L = 0.02, B = 0.02, ap = 1, P = 4e6, v = 0.5, tmax = -1, dp0 = 0.8e-3, hfac = 0.875;
  PetscInt         nl = 3, ends = 0, flaw = 0, seed = 1;
  PetscBool        dry = PETSC_FALSE, hold = PETSC_FALSE, holdset = PETSC_FALSE, flawset = PETSC_FALSE, pre = PETSC_TRUE, preset = PETSC_FALSE;
  PetscReal        jit = 0, ramp = 2e-4;
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftRockMaterial m    = {2650.0, 6.31e9, 0.2, 25.3e6, 18.975e6, 35.0, 1.0}; /* E, c, R_t calibrated: see the header */
  PetscMPIInt      rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift hydraulic fracturing scene (two water-filled flaws under compression)", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_hydrofrac_width", "Sample width W (m)", "RIFTSCENEHYDROFRAC", W, &W, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_height", "Sample height H (m)", "RIFTSCENEHYDROFRAC", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_beta", "Flaw inclination beta from the x axis (degrees)", "RIFTSCENEHYDROFRAC", beta, &beta, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_alpha", "Bridge angle alpha between the line joining the inner tips and the flaws (degrees)", "RIFTSCENEHYDROFRAC", alpha, &alpha, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_flaw_length", "Flaw length L (m)", "RIFTSCENEHYDROFRAC", L, &L, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_bridge", "Bridge length B, inner tip to inner tip (m)", "RIFTSCENEHYDROFRAC", B, &B, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_aperture", "Flaw aperture in units of dp (lattice sites within aperture/2 of a flaw are water)", "RIFTSCENEHYDROFRAC", ap, &ap, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_pressure", "Water pressure P in the flaws (Pa)", "RIFTSCENEHYDROFRAC", P, &P, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_speed", "Speed of each platen v (m/s)", "RIFTSCENEHYDROFRAC", v, &v, NULL));
  PetscCall(PetscOptionsEList("-rift_hydrofrac_ends", "Platen ends: smooth (lateral Poisson velocity) or rough (clamped)", "RIFTSCENEHYDROFRAC", HydrofracEnds, 2, HydrofracEnds[ends], &ends, NULL));
  PetscCall(PetscOptionsInt("-rift_hydrofrac_platen_layers", "Particle layers of each platen (>= support/dp)", "RIFTSCENEHYDROFRAC", nl, &nl, NULL));
  PetscCall(PetscOptionsBool("-rift_hydrofrac_dry", "Empty flaws (no water, no water module): the dry reference", "RIFTSCENEHYDROFRAC", dry, &dry, NULL));
  PetscCall(PetscOptionsEList("-rift_hydrofrac_flaw", "The flaws during the loading: sealed (the water keeps its mass, its pressure follows the flaw's volume) or hold (a pump holds P: the water's density is reset to rho(P) after every step)", "RIFTSCENEHYDROFRAC", HydrofracFlaws, 2, HydrofracFlaws[flaw], &flaw, &flawset));
  PetscCall(PetscOptionsBool("-rift_hydrofrac_hold_pressure", "Synonym of -rift_hydrofrac_flaw hold (1) or sealed (0)", "RIFTSCENEHYDROFRAC", hold, &hold, &holdset));
  PetscCall(PetscOptionsBool("-rift_hydrofrac_prestage", "Pressurise the flaws before the loading (the relaxation pre-stage, -rift_relax_*: platens still, pump on, failure on (-rift_relax_failure), damping on, until at rest); 0: the water at P at t = 0 in unstressed rock", "RIFTSCENEHYDROFRAC", pre, &pre, &preset));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_prestage_ramp", "Time over which the pre-stage ramps the flaw pressure from 0 to P (s; 0: P at once)", "RIFTSCENEHYDROFRAC", ramp, &ramp, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_jitter", "Random displacement of the sample's lattice sites, uniform in [-j dp, j dp] per direction (units of dp; 0: the regular lattice)", "RIFTSCENEHYDROFRAC", jit, &jit, NULL));
  PetscCall(PetscOptionsInt("-rift_hydrofrac_seed", "Seed of the lattice jitter (a hash of the seed and the lattice indices: rank independent)", "RIFTSCENEHYDROFRAC", seed, &seed, NULL));
  PetscCall(PetscOptionsReal("-rift_hydrofrac_tmax", "Default final time (s; negative: twice the time to the intact Mohr-Coulomb UCS)", "RIFTSCENEHYDROFRAC", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(W > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Sample width %g and height %g must be positive (m)", (double)W, (double)H);
  PetscCheck(L > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_flaw_length %g must be positive (m)", (double)L);
  PetscCheck(B > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_bridge %g must be positive (m): the flaws would touch or overlap", (double)B);
  PetscCheck(ap > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_aperture %g must be positive (units of dp)", (double)ap);
  PetscCheck(P >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_pressure %g must be non-negative (Pa, compression positive)", (double)P);
  PetscCheck(v > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_speed %g must be positive (m/s)", (double)v);
  PetscCheck(nl >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_platen_layers %" PetscInt_FMT " must be positive", nl);
  PetscCheck(!(holdset && flawset && (hold ? 1 : 0) != flaw), comm, PETSC_ERR_ARG_INCOMP, "-rift_hydrofrac_hold_pressure %s contradicts -rift_hydrofrac_flaw %s: give one of them", hold ? "1" : "0", HydrofracFlaws[flaw]);
  if (holdset) flaw = hold ? 1 : 0;
  hold = (PetscBool)(flaw == 1);
  PetscCheck(!(hold && dry), comm, PETSC_ERR_ARG_INCOMP, "-rift_hydrofrac_flaw hold (-rift_hydrofrac_hold_pressure) holds the pressure of the flaw water, but -rift_hydrofrac_dry leaves the flaws empty: drop one of them");
  PetscCheck(!(pre && preset && dry), comm, PETSC_ERR_ARG_INCOMP, "-rift_hydrofrac_prestage pressurises the flaw water, but -rift_hydrofrac_dry leaves the flaws empty: drop one of them");
  if (dry) pre = PETSC_FALSE; /* nothing to pressurise */
  PetscCheck(jit >= 0 && jit < 0.25, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_jitter %g must lie in [0, 0.25) (units of dp: larger moves change which pairs the kernel support holds)", (double)jit);
  PetscCheck(ramp >= 0 && std::isfinite(ramp), comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_prestage_ramp %g must be finite and non-negative (s)", (double)ramp);
  PetscCheck(seed >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_seed %" PetscInt_FMT " must be non-negative", seed);
  /* the pressurised start is the relaxation pre-stage with the scene's defaults; the -rift_relax_* options, read after
     the scene, override them, and the pre-stage hook checks the result (RIFT_PRESTAGE_SETUP) */
  if (pre) {
    PetscCall(RiftSetRelaxation(rift, 5e-3, 2e4, 1e-2, NULL));
    PetscCall(RiftSetRelaxationWater(rift, PETSC_FALSE, 1e-2));
    PetscCall(RiftSetRelaxationFailure(rift, PETSC_TRUE)); /* what P alone breaks breaks before the loading */
  }

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, hfac));
  if (!dry) {
    const PetscReal rho0 = 1000.0, c0 = PetscMax(1500.0, std::sqrt(100.0 * P / rho0));
    PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
    PetscCall(RiftWaterSetReference(rift, rho0, c0));
  }
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT)); /* broken particles move by contact (docs/physics.md §3) */
  /* a material the program set before RiftSetUp() (ex10's calibration, after adding the rock module) beats this one */
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetArtificialStress(rift, 0.3)); /* the paper's (Table 1), see the header */
  PetscCall(RiftContactSetParameters(rift, 0.2e9, 35.0));
  /* past the peak the crushed zone packs more than the module's default 12 contacts on a particle (the paper's
     soft contact, k_n dp = 160 kPa, under tens of MPa): "more than 12 contacts" stopped runs at P = 8 MPa */
  PetscCall(RiftContactSetSlots(rift, 16));
  PetscCall(RiftRockSetViscosity(rift, 2.0, 4.0)); /* Table 1 */
  if (!dry) PetscCall(RiftCouplingSetRepulsion(rift, 1e4)); /* see the header (no coupling without water) */
  if (!dry) PetscCall(RiftWaterSetViscosity(rift, 0.1, 0.0)); /* no water module when dry */

  RiftRockMaterial mo; /* with the -rift_rock_* options */
  PetscCall(RiftRockGetMaterial(rift, &mo));
  PetscReal dp, h, nu = mo.nu;
  PetscCall(RiftGetSpacing(rift, &dp, &h)); /* -rift_dp, -rift_h_over_dp may override */
  PetscCheck(2 * h > dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "The kernel support 2h = %g dp does not reach the nearest neighbour: raise -rift_h_over_dp", (double)(2 * h / dp));
  PetscCheck(nl * dp >= 2 * h - 1e-12 * dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_platen_layers %" PetscInt_FMT " is thinner than the kernel support 2h = %g dp", nl, (double)(2 * h / dp));

  /* the lattice sample */
  PetscCall(RiftCheckParticleBudget(rift, (std::floor(W / dp + 0.5) + 2) * (std::floor(H / dp + 1e-9) + 2 * nl), "the sample's lattice")); /* before the loops (with platen rows) */
  const PetscInt  nx = (PetscInt)std::floor(W / dp + 0.5), ny = (PetscInt)std::floor(H / dp + 1e-9);
  const PetscReal Ws = nx * dp, Hs = ny * dp;
  PetscCheck(nx >= 8 && ny >= 8, comm, PETSC_ERR_ARG_OUTOFRANGE, "The sample %g x %g m has only %" PetscInt_FMT " x %" PetscInt_FMT " particles at dp = %g: refine -rift_dp", (double)W, (double)H, nx, ny, (double)dp);

  /* the flaws */
  const PetscReal b = beta * M_PI / 180, ab = (beta + alpha) * M_PI / 180;
  const PetscReal u[2] = {std::cos(b), std::sin(b)}, d[2] = {std::cos(ab), std::sin(ab)};
  PetscReal       F[2][2][2]; /* flaw k, end e (0: inner tip, 1: outer tip), coordinate */
  for (PetscInt c = 0; c < 2; c++) {
    F[0][0][c] = 0.5 * B * d[c], F[0][1][c] = F[0][0][c] + L * u[c];
    F[1][0][c] = -0.5 * B * d[c], F[1][1][c] = F[1][0][c] - L * u[c];
  }
  PetscCheck(std::cos(alpha * M_PI / 180) > -1 + 1e-12, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_hydrofrac_alpha %g puts the flaws on top of each other", (double)alpha);
  for (PetscInt k = 0; k < 2; k++)
    for (PetscInt e = 0; e < 2; e++) {
      const PetscReal *t = F[k][e], mg = 2 * dp + 0.5 * ap * dp;
      PetscCheck(PetscAbsReal(t[0]) <= 0.5 * Ws - mg && PetscAbsReal(t[1]) <= 0.5 * Hs - mg, comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "Flaw %" PetscInt_FMT " (%s tip at (%g, %g) mm) lies outside the sample [%g, %g] x [%g, %g] mm less a margin of %g mm: shorten -rift_hydrofrac_flaw_length or -rift_hydrofrac_bridge, or change the angles", k + 1,
                 e ? "outer" : "inner", (double)(1e3 * t[0]), (double)(1e3 * t[1]), (double)(-500 * Ws), (double)(500 * Ws), (double)(-500 * Hs), (double)(500 * Hs), (double)(1e3 * mg));
    }
  {
    const PetscReal sd = SegSegDist(F[0][0], F[0][1], F[1][0], F[1][1]), need = ap * dp + 2 * h + dp;
    PetscCheck(sd >= need, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "The two flaws overlap or nearly touch: their distance %g mm is below aperture + kernel support + dp = %g mm (no intact rock between them); lengthen -rift_hydrofrac_bridge, shorten -rift_hydrofrac_flaw_length or change -rift_hydrofrac_alpha",
               (double)(1e3 * sd), (double)(1e3 * need));
  }

  if (tmax < 0) { /* twice the time to the intact sample's Mohr-Coulomb UCS (the flawed one fails earlier) */
    const PetscReal E = mo.E, c = mo.cohesion, phi = mo.friction, K = mo.strength_reduction;
    const PetscReal s = std::sin(phi * M_PI / 180), ucs = 2 * c / K * std::cos(phi * M_PI / 180) / (1 - s), eps = ucs * (1 - nu * nu) / E;
    tmax = 2.0 * eps * Hs / (2 * v);
  }
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  {
    /* room for the broken particles the failing sample ejects past the platens (the paper's soft
       contact, k_n dp = 160 kPa, holds them back only weakly) */
    const PetscReal lo[2] = {-Ws - 4 * h, -0.75 * Hs - (nl + 4) * dp - 4 * h}, hi[2] = {Ws + 4 * h, 0.75 * Hs + (nl + 4) * dp + 4 * h};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }

  /* lattice sites of the sample: which are water */
  const PetscReal        erate = 2 * v / Hs, nups = ends == 0 ? nu / (1 - nu) : 0;
  std::vector<PetscReal> sx((size_t)2 * nx * ny);
  std::vector<char>      wet((size_t)nx * ny, 0);
  for (PetscInt j = 0; j < ny; j++)
    for (PetscInt i = 0; i < nx; i++) {
      PetscReal *p = &sx[(size_t)2 * (j * nx + i)];
      p[0] = -0.5 * Ws + (i + 0.5) * dp, p[1] = -0.5 * Hs + (j + 0.5) * dp;
      for (PetscInt k = 0; k < 2; k++)
        if (SegDist(p, F[k][0], F[k][1]) < 0.5 * ap * dp) wet[(size_t)j * nx + i] = 1;
    }
  PetscInt nclose = 0;
  for (PetscInt k = 0; k < 2; k++) { /* no kernel bond across a flaw */
    const PetscReal rc = 2 * h, reach = rc + ap * dp, nrm[2] = {-u[1], u[0]};
    std::vector<PetscInt> cand;
    for (PetscInt s = 0; s < nx * ny; s++)
      if (SegDist(&sx[2 * s], F[k][0], F[k][1]) < reach) cand.push_back(s);
    for (PetscBool changed = PETSC_TRUE; changed;) {
      changed = PETSC_FALSE;
      for (size_t A = 0; A < cand.size(); A++)
        for (size_t Bq = A + 1; Bq < cand.size(); Bq++) {
          const PetscInt   p = cand[A], q = cand[Bq];
          const PetscReal *xp = &sx[2 * p], *xq = &sx[2 * q];
          if (wet[p] || wet[q]) continue;
          const PetscReal dx = xp[0] - xq[0], dy = xp[1] - xq[1];
          if (dx * dx + dy * dy >= rc * rc) continue;
          if (!SegCross(xp, xq, F[k][0], F[k][1], 1e-12 * dp * dp * dp * dp)) continue;
          const PetscReal dpn = SegDist(xp, F[k][0], F[k][1]), dqn = SegDist(xq, F[k][0], F[k][1]);
          PetscInt        w;
          if (PetscAbsReal(dpn - dqn) > 1e-9 * dp) w = dpn < dqn ? p : q;
          else w = ((xp[0] - F[k][0][0]) * nrm[0] + (xp[1] - F[k][0][1]) * nrm[1]) > 0 ? p : q;
          wet[w] = 1, changed = PETSC_TRUE, nclose++;
        }
    }
  }

  std::vector<PetscReal> x[4], vel[4], p0; /* sample rock, top platen, bottom platen, water */
  for (PetscInt j = -nl; j < ny + nl; j++)
    for (PetscInt i = 0; i < nx; i++) {
      PetscReal xx = -0.5 * Ws + (i + 0.5) * dp, yy = -0.5 * Hs + (j + 0.5) * dp;
      PetscInt  g  = j < 0 ? 2 : (j >= ny ? 1 : 0);
      if (jit > 0 && g == 0) xx += jit * dp * Jitter(seed, i, j, 0), yy += jit * dp * Jitter(seed, i, j, 1); /* the sample only: the platens stay flat */
      if (g == 0 && wet[(size_t)j * nx + i]) g = 3;
      x[g].push_back(xx), x[g].push_back(yy);
      if (g == 0 || g == 3) vel[g].push_back(nups * erate * xx), vel[g].push_back(-erate * yy);
      else vel[g].push_back(nups * erate * xx), vel[g].push_back(g == 1 ? -v : v);
      if (g == 3) p0.push_back(P);
    }
  PetscCheck(p0.size() > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "No lattice site lies in the flaws: raise -rift_hydrofrac_aperture or refine -rift_dp");
  PetscCall(PetscInfo(NULL, "hydrofrac: %zu water particles (%" PetscInt_FMT " added to close bonds across the flaws)\n", p0.size(), nclose));
  if (!dry) PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, (PetscInt)p0.size(), x[3].data(), vel[3].data(), p0.data()));
  if (hold) {
    HoldCtx *hc;
    PetscCall(PetscNew(&hc));
    hc->P = P, hc->rho = -1;
    PetscCall(RiftMonitorSet(rift, HoldPressure, hc, HoldDestroy));
  }
  { /* with the pressurised start the pump and the platens; without it, only the check of the options */
    PreCtx *pc;
    PetscCall(PetscNew(&pc));
    pc->pump.P = P, pc->pump.rho = -1, pc->v = v, pc->erate = erate, pc->nups = nups, pc->ramp = ramp, pc->pre = pre;
    PetscCall(RiftSetPreStageHook(rift, PreStage, pc, HoldDestroy));
  }
  PetscCall(PetscInfo(NULL, "hydrofrac: flaws %s during the loading, %s start, lattice jitter %g dp (seed %" PetscInt_FMT ")\n", HydrofracFlaws[flaw], pre ? "pressurised (pre-stage)" : "sudden", (double)jit, seed));
  for (PetscInt g = 0; g < 3; g++) { /* one body: the platens are bonded to the sample */
    PetscCall(RiftSetBody(rift, 0, g));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x[g].size() / 2), x[g].data(), vel[g].data(), NULL));
  }
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscFunctionReturn(0);
}
