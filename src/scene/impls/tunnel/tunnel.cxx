/* The Jigongling karst tunnel (docs/physics.md §8.2; the paper's §4): a 2D section W x H of rock with
   fixed outer boundaries, a horseshoe tunnel face (a semicircular crown of radius r_c on a
   rectangle 2 r_c wide and h_w high) whose floor is at y_f, and above its crown a circular karst
   cave of radius R whose lowest point is D (the water-resistant wall) above the crown, filled with
   water to the fraction `fill` of its height, at hydrostatic pressure plus `cave_pressure`.  The default
   fill is the paper's: its 1,512 water particles at dp 0.2 m cover 53.5 % of a 6 m cave's area, a free
   surface at 0.527 of the cave's height (the same fraction for every R, docs/starts.md).
   The rock starts in a geostatic state (RiftRockSetInitialStress): sigma_yy = -(rho g (H - y) +
   p_top), sigma_xx = sigma_zz = K0 sigma_yy, K0 = nu/(1 - nu) by default.  The outer boundary is
   `nl` layers of fixed rock (motion group 1) bonded to the section.  Material: Table 2 (E 3 GPa,
   nu 0.3, rho 2500, phi 35 deg, c 25 MPa, R_t 12.5 MPa, k_n 9.6 MPa/m, contact friction 30 deg),
   strength reduction K (c/K, R_t/K) and a calibration factor S on Table 2's strengths; artificial viscosity 2/4 and artificial stress 0.3 as in
   Table 2.  Every dimension is an option (-rift_tunnel_*). */
#include <rift/private/riftimpl.h>
#include <rifttunnel.h>
#include <cmath>
#include <vector>

typedef struct {
  PetscReal rho, g, H, ptop, K0;
} TunnelStress;

/* the scene's private data (RiftSceneSetContext): the geometry as built and the context of the initial stress */
typedef struct {
  RiftTunnelGeometry geo;
  TunnelStress       stress;
  PetscBool          geostatic;
  PetscReal          pcave;
} TunnelScene;

static PetscErrorCode TunnelSceneDestroy(void **ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

static PetscErrorCode TunnelSceneView(Rift rift, PetscViewer viewer)
{
  TunnelScene              *ts;
  const RiftTunnelGeometry *g;

  PetscFunctionBegin;
  PetscReal                 c0;

  PetscCall(RiftSceneGetContext(rift, &ts));
  PetscCall(RiftWaterGetReference(rift, NULL, &c0)); /* the c0 in effect, -rift_water_c0 included */
  g = &ts->geo;
  PetscCall(PetscViewerASCIIPrintf(viewer, "karst tunnel: section %g x %g m; tunnel floor at %g m, %g m wide, walls %g m, crown radius %g m\n", (double)g->W, (double)g->H, (double)g->yf, (double)(2 * g->rc), (double)g->hw, (double)g->rc));
  PetscCall(PetscViewerASCIIPrintf(viewer, "cave: radius R %g m, wall D %g m above the crown, filled to %g of its height (surface at %g m), extra pressure %g Pa; water c0 %g m/s\n", (double)g->R, (double)g->D, (double)g->fill, (double)g->yfill, (double)ts->pcave, (double)c0));
  PetscCall(PetscViewerASCIIPrintf(viewer, "strengths: Table 2's times S %g over K %g; %s\n", (double)g->S, (double)g->K, ts->geostatic ? "geostatic start" : "stress-free start loaded by gravity"));
  if (ts->geostatic) PetscCall(PetscViewerASCIIPrintf(viewer, "geostatic stress: K0 %g, overburden %g Pa\n", (double)ts->stress.K0, (double)ts->stress.ptop));
  PetscFunctionReturn(0);
}

static PetscErrorCode Geostatic(const PetscReal x[], PetscReal sigma[], void *ctx)
{
  const TunnelStress *s = (const TunnelStress *)ctx;
  PetscFunctionBegin;
  const PetscReal sv = -(s->rho * s->g * (s->H - x[1]) + s->ptop);
  sigma[0] = s->K0 * sv; /* xx */
  sigma[1] = sv;         /* yy */
  sigma[2] = 0;          /* xy */
  sigma[3] = s->K0 * sv; /* zz */
  PetscFunctionReturn(0);
}

/* the fraction of a circle's height below the level that covers the paper's fraction of its area: 1,512
   particles of dp^2 = 0.04 m^2 in a cave of radius 6 m; a segment of half-angle a covers (a - sin a cos a)/pi */
static PetscReal PaperFill(void)
{
  const PetscReal farea = 1512 * 0.04 / (PETSC_PI * 36.0);
  PetscReal       lo = 0, hi = 1;
  for (int k = 0; k < 60; k++) {
    const PetscReal x = 0.5 * (lo + hi), a = std::acos(1 - 2 * x), f = (a - std::sin(a) * std::cos(a)) / PETSC_PI;
    if (f < farea) lo = x;
    else hi = x;
  }
  return 0.5 * (lo + hi);
}

/* the default sound speed of the water: 25 times the free fall from the cave top to the tunnel floor (see its use) */
static PetscReal TunnelC0(PetscReal yf, PetscReal hw, PetscReal rc, PetscReal D, PetscReal R, PetscReal g)
{
  const PetscReal ycave = yf + hw + rc + D + R; /* as ycv below: the same operations, the same bits */
  return 25 * std::sqrt(2 * g * (ycave + R - yf));
}

/**
 * @def RIFTSCENETUNNEL
 * @brief RIFTSCENETUNNEL - "tunnel": water inrush into the Jigongling karst tunnel (docs/physics.md §8.2; the paper's
 * §4), the main job.
 *
 * A 2D rock section W x H with fixed outer boundaries (nl layers of fixed rock, motion group 1, bonded to the section)
 * holds a horseshoe tunnel face (a semicircular crown of radius r_c on a rectangle 2 r_c wide and h_w high, floor at
 * y_f) and above its crown a circular karst cave of radius R whose lowest point is D (the water-resistant wall) above
 * the crown, filled with water to the fraction fill of its height, hydrostatic plus the cave pressure.  The rock starts
 * geostatic (RiftRockSetInitialStress(): sigma_yy = -(rho g (H - y) + p_top), sigma_xx = sigma_zz = K0 sigma_yy)
 * unless -rift_tunnel_geostatic false.  Material of the paper's Table 2: rho 2500 kg/m^3, E 3 GPa, nu 0.3, phi 35
 * degrees, c 25 MPa and R_t 12.5 MPa times the calibration factor S and divided by K, rock viscosity 2/4, artificial
 * stress 0.3, contact 9.6 MPa/m and 30 degrees, broken rock meets the water as a wall (RiftCouplingSetBrokenAsWall()),
 * rock CFL 0.45; dp 0.2 m, h/dp 1.3 for the water and 1.0 for the rock; g 9.8 m/s^2.  Modules: rock, contact, gravity,
 * water, and so coupling.  RiftTunnelGetGeometry() returns the geometry as built.
 *
 * @par Options Database Keys
 * - `-rift_tunnel_width <70>`, `-rift_tunnel_height <70>` - the section W x H (m)
 * - `-rift_tunnel_floor <20>` - height y_f of the tunnel floor (m)
 * - `-rift_tunnel_crown_radius <5>` - crown radius r_c (m)
 * - `-rift_tunnel_wall_height <4>` - height h_w of the straight tunnel walls (m)
 * - `-rift_tunnel_cave_radius <6>` - cave radius R (m)
 * - `-rift_tunnel_thickness <1>` - thickness D of the rock between crown and cave (m; at least 2 dp)
 * - `-rift_tunnel_fill <0.527>` - fraction of the cave's height filled with water (the paper's 53.5 % of the area)
 * - `-rift_tunnel_cave_pressure <0>` - extra water pressure in the cave (Pa)
 * - `-rift_tunnel_overburden <0>` - vertical stress on the top of the section (Pa)
 * - `-rift_tunnel_strength_reduction <1>` - strength-reduction factor K
 * - `-rift_tunnel_strength_scale <1/15>` - factor S on Table 2's strengths c and R_t
 * - `-rift_tunnel_geostatic <true>` - start from the geostatic stress
 * - `-rift_tunnel_K0 <-1>` - horizontal-to-vertical stress ratio (negative: nu/(1 - nu))
 * - `-rift_tunnel_c0 <0>` - sound speed of the water (m/s; 0: 25 times the free-fall speed from the cave top to the tunnel floor)
 * - `-rift_tunnel_boundary_layers <-1>` - layers of fixed rock around the section (negative: the kernel support)
 * - `-rift_tunnel_rock_h_over_dp <1>` - h/dp of the rock (RiftSetPhaseSmoothing())
 * - `-rift_tunnel_tmax <2>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex13_tunnel.cxx (the main job of the README)
 *
 * @see RiftTunnelGetGeometry(), RiftTunnelInOpening(), RiftTunnelInCave(), RiftSetRelaxation(), RIFTPHYSICSCOUPLING
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Tunnel(Rift rift)
{
  PetscReal        W = 70, H = 70, yf = 20, rc = 5, hw = 4, R = 6, D = 1, fill = PaperFill(), pcave = 0, ptop = 0, K = 1, S = 1.0 / 15, K0 = -1, dp0 = 0.2, hfac = 1.3, hrock = 1.0, c0 = 0, tmax = 2, gmag = 9.8;
  PetscInt         nl = -1;
  PetscBool        geostatic = PETSC_TRUE;
  RiftRockMaterial m    = {2500.0, 3e9, 0.3, 25e6, 12.5e6, 35.0, 1.0};
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  TunnelStress    *st;
  TunnelScene     *scene;

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift karst tunnel scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_tunnel_width", "Width W of the section (m)", "RIFTSCENETUNNEL", W, &W, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_height", "Height H of the section (m)", "RIFTSCENETUNNEL", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_floor", "Height y_f of the tunnel floor above the bottom (m)", "RIFTSCENETUNNEL", yf, &yf, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_crown_radius", "Radius r_c of the semicircular crown; the tunnel is 2 r_c wide (m)", "RIFTSCENETUNNEL", rc, &rc, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_wall_height", "Height h_w of the straight tunnel walls below the crown (m)", "RIFTSCENETUNNEL", hw, &hw, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_cave_radius", "Radius R of the karst cave (m)", "RIFTSCENETUNNEL", R, &R, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_thickness", "Thickness D of the water-resistant rock between crown and cave (m)", "RIFTSCENETUNNEL", D, &D, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_fill", "Fraction of the cave's height filled with water (default: the paper's 53.5 % of the area; 1: full)", "RIFTSCENETUNNEL", fill, &fill, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_cave_pressure", "Extra water pressure in the cave (Pa; the field event had 0.2 MPa)", "RIFTSCENETUNNEL", pcave, &pcave, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_overburden", "Vertical stress on the top of the section (Pa)", "RIFTSCENETUNNEL", ptop, &ptop, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_strength_reduction", "Strength-reduction factor K (c/K, R_t/K; Table 3)", "RIFTSCENETUNNEL", K, &K, NULL));
  PetscCall(PetscOptionsBool("-rift_tunnel_geostatic", "Start from the geostatic stress (false: stress-free rock loaded by gravity at t = 0)", "RIFTSCENETUNNEL", geostatic, &geostatic, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_strength_scale", "Factor S on Table 2's particle strengths c and R_t (calibration of the particle strengths; with K: c S/K, R_t S/K)", "RIFTSCENETUNNEL", S, &S, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_K0", "Horizontal-to-vertical ratio of the geostatic stress (negative: nu/(1 - nu))", "RIFTSCENETUNNEL", K0, &K0, NULL));
  c0 = TunnelC0(yf, hw, rc, D, R, gmag); /* the real default, for -help (0 given: the same, below) */
  PetscCall(PetscOptionsReal("-rift_tunnel_c0", "Sound speed of the water (m/s; default 25 times the free-fall speed from the cave top to the tunnel floor; 0: the same)", "RIFTSCENETUNNEL", c0, &c0, NULL));
  PetscCall(PetscOptionsInt("-rift_tunnel_boundary_layers", "Layers of fixed rock around the section (negative: the kernel support)", "RIFTSCENETUNNEL", nl, &nl, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_rock_h_over_dp", "Smoothing length of the rock over dp (the paper's 1.0; the water keeps -rift_h_over_dp)", "RiftSetPhaseSmoothing", hrock, &hrock, NULL));
  PetscCall(PetscOptionsReal("-rift_tunnel_tmax", "Default final time (s)", "RIFTSCENETUNNEL", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(W > 0 && H > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_width %g and -rift_tunnel_height %g must be positive (m)", (double)W, (double)H);
  PetscCheck(rc > 0 && hw >= 0 && R > 0 && D > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_crown_radius %g, -rift_tunnel_cave_radius %g and -rift_tunnel_thickness %g must be positive, -rift_tunnel_wall_height %g non-negative (m)", (double)rc, (double)R, (double)D, (double)hw);
  PetscCheck(fill > 0 && fill <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_fill %g must lie in (0, 1]", (double)fill);
  PetscCheck(pcave >= 0 && ptop >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_cave_pressure %g and -rift_tunnel_overburden %g must be non-negative (Pa)", (double)pcave, (double)ptop);
  PetscCheck(K > 0 && S > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_strength_reduction %g and -rift_tunnel_strength_scale %g must be positive", (double)K, (double)S);
  PetscCheck(hrock > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_rock_h_over_dp %g must be positive (1.0 is the paper's)", (double)hrock);
  PetscCheck(c0 >= 0 && tmax > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_c0 %g must be non-negative and -rift_tunnel_tmax %g positive", (double)c0, (double)tmax);
  const PetscReal xc = 0.5 * W, ycr = yf + hw + rc, ycv = ycr + D + R; /* crown top, cave centre */
  PetscCheck(yf > 0 && 2 * rc < W, comm, PETSC_ERR_ARG_OUTOFRANGE, "The tunnel (floor at %g m, %g m wide) must lie inside the section (%g x %g m): rock below its floor and beside it", (double)yf, (double)(2 * rc), (double)W, (double)H);
  PetscCheck(ycv + R < H && 2 * R < W, comm, PETSC_ERR_ARG_OUTOFRANGE, "The cave (top at %g m, %g m wide) must lie inside the section (height %g m, width %g m): lower -rift_tunnel_floor, -rift_tunnel_thickness or -rift_tunnel_cave_radius, or enlarge the section", (double)(ycv + R), (double)(2 * R), (double)H, (double)W);
  m.cohesion *= S, m.tensile *= S;
  m.strength_reduction = K;

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, hfac));
  PetscCall(RiftSetPhaseSmoothing(rift, RIFT_PHASE_ROCK, hrock)); /* the paper's h = dp for rock (docs/performance.md: the accuracy tables at 1.0 and 1.3) */
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetViscosity(rift, 2.0, 4.0));   /* Table 2 */
  PetscCall(RiftRockSetArtificialStress(rift, 0.3)); /* Table 2 */
  /* with Table 2's viscosity the relaxed section stays quiet to c dt/h = 0.55 at dp 0.2 and 0.5 m and blows up at 0.6
     (docs/performance.md, the time-step table): 0.45 keeps a fifth of margin */
  PetscCall(RiftSetRockCFL(rift, 0.45));
  PetscCall(RiftContactSetParameters(rift, 9.6e6, 30.0));
  /* c0 >= 10 max|v| (docs/physics.md §4): the jets through the cracks reach 2.5-3.2 times the free fall from the cave top
     to the tunnel floor (53-66 m/s at dp 0.2 m), and with c0 = 10 v_top a dp 0.2 m run stopped at 1.48 s on a water
     density outside [0.5, 2] rho0; 25 v_top ran through (docs/performance.md).  The rock's step binds up to
     c0 + |v| ~ 900 m/s, so the water's larger c0 costs no step */
  if (c0 == 0) c0 = TunnelC0(yf, hw, rc, D, R, gmag);
  /* Broken rock meets the water as a moving wall, like intact rock (RiftCouplingSetBrokenAsWall): with
     Monaghan's repulsion switching on as a wall particle breaks, water the wall law had let within 0.3-0.75 dp
     of it was thrown at 10^2-10^4 m/s and runs blew up (R 6, D 1, K 1.4 at 1.45 s; R 8 at 0.19 s) */
  PetscCall(RiftCouplingSetBrokenAsWall(rift, PETSC_TRUE));
  PetscCall(RiftWaterSetReference(rift, 1000.0, c0));
  /* water cavitates (RiftWaterSetPressureFloor): at c0 = 519 m/s the Tait pressure of spray 22 % below rho0 is -32 MPa,
     and two such particles 0.1 dp apart in the tunnel were thrown to 140 m/s (R 6, D 1, K 1, dp 0.2 m, t = 1.46 s:
     docs/tunnel.md); real water pulls no harder than a vacuum */
  PetscCall(RiftWaterSetPressureFloor(rift, -101325.0));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));
  {
    const PetscReal g[2] = {0, -gmag};
    PetscCall(RiftSetGravity(rift, g));
  }
  RiftRockMaterial mo; /* with the -rift_rock_* options */
  PetscCall(RiftRockGetMaterial(rift, &mo));
  PetscReal dp, h;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  /* a wall of one particle layer lets water squeeze through intact rock without any crack (seen at dp = D) */
  PetscCheck(D >= 2 * dp - 1e-9 * dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "The wall between cave and tunnel (-rift_tunnel_thickness %g m) is less than two particle layers at dp = %g m, so water would pass through intact rock: lower -rift_dp to at most %g m or thicken the wall", (double)D, (double)dp, (double)(0.5 * D));
  if (nl < 0) nl = (PetscInt)std::ceil(2 * h / dp - 1e-9);
  PetscCheck(nl * dp >= 2 * h - 1e-9 * dp, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_tunnel_boundary_layers %" PetscInt_FMT " is thinner than the kernel support 2h = %g dp", nl, (double)(2 * h / dp));
  PetscCall(PetscNew(&scene)); /* the Rift owns it, and with it the context of the initial stress */
  PetscCall(RiftSceneSetContext(rift, scene, TunnelSceneDestroy));
  PetscCall(RiftSceneSetView(rift, TunnelSceneView));
  st      = &scene->stress;
  st->rho = mo.rho0, st->g = gmag, st->H = H, st->ptop = ptop, st->K0 = K0 < 0 ? mo.nu / (1 - mo.nu) : K0;
  scene->geostatic = geostatic, scene->pcave = pcave;
  if (geostatic) PetscCall(RiftRockSetInitialStress(rift, Geostatic, st));
  {
    const PetscReal b = (nl + 2) * dp, lo[2] = {-b, -b}, hi[2] = {W + b, H + b};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }
  /* the lattice: rock outside the openings, water in the filled part of the cave */
  const PetscInt         nx = (PetscInt)std::floor(W / dp + 0.5), ny = (PetscInt)std::floor(H / dp + 0.5);
  const PetscReal        yfill = ycv - R + fill * 2 * R, rhow = 1000.0;
  RiftTunnelGeometry *geo = &scene->geo; /* the geometry as built, for the lattice and the monitors (RiftTunnelGetGeometry) */
  geo->W = W, geo->H = H, geo->yf = yf, geo->rc = rc, geo->hw = hw, geo->R = R, geo->D = D, geo->fill = fill;
  geo->xc = xc, geo->ycrown = ycr, geo->ycave = ycv, geo->yfill = yfill, geo->K = K, geo->S = S;
  std::vector<PetscReal> xr, xb, xw, pw;
  for (PetscInt j = -nl; j < ny + nl; j++)
    for (PetscInt i = -nl; i < nx + nl; i++) {
      const PetscReal x = (i + 0.5) * dp, y = (j + 0.5) * dp;
      if (i < 0 || j < 0 || i >= nx || j >= ny) { /* fixed boundary */
        xb.push_back(x), xb.push_back(y);
        continue;
      }
      if (RiftTunnelInOpening(geo, x, y)) continue;
      if (RiftTunnelInCave(geo, x, y)) {
        if (y < yfill) xw.push_back(x), xw.push_back(y), pw.push_back(rhow * gmag * (yfill - y) + pcave);
        continue;
      }
      xr.push_back(x), xr.push_back(y);
    }
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)xr.size() / 2, xr.data(), NULL, NULL));
  PetscCall(RiftSetBody(rift, 0, 1));
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)xb.size() / 2, xb.data(), NULL, NULL));
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, (PetscInt)pw.size(), xw.data(), NULL, pw.data()));
  PetscFunctionReturn(0);
}

/* the fields of RiftTunnelGeometry (include/rift.h) */
/** @var RiftTunnelGeometry::W
 *  width of the section (-rift_tunnel_width) */
/** @var RiftTunnelGeometry::H
 *  height of the section (-rift_tunnel_height) */
/** @var RiftTunnelGeometry::yf
 *  height y_f of the tunnel floor above the bottom of the section (-rift_tunnel_floor) */
/** @var RiftTunnelGeometry::rc
 *  radius r_c of the tunnel's semicircular crown; the tunnel is 2 r_c wide (-rift_tunnel_crown_radius) */
/** @var RiftTunnelGeometry::hw
 *  height h_w of the straight tunnel walls below the crown (-rift_tunnel_wall_height) */
/** @var RiftTunnelGeometry::R
 *  radius of the karst cave (-rift_tunnel_cave_radius) */
/** @var RiftTunnelGeometry::D
 *  thickness of the water-resistant rock between the crown and the cave (-rift_tunnel_thickness) */
/** @var RiftTunnelGeometry::fill
 *  fraction of the cave's height filled with water (-rift_tunnel_fill) */
/** @var RiftTunnelGeometry::xc
 *  x of the tunnel axis and the cave centre, W/2 */
/** @var RiftTunnelGeometry::ycrown
 *  y of the crown top, y_f + h_w + r_c */
/** @var RiftTunnelGeometry::ycave
 *  y of the cave centre, y_crown + D + R */
/** @var RiftTunnelGeometry::yfill
 *  y of the initial water surface in the cave */
/** @var RiftTunnelGeometry::K
 *  strength-reduction factor (-rift_tunnel_strength_reduction) */
/** @var RiftTunnelGeometry::S
 *  factor on the particle strengths c and R_t (-rift_tunnel_strength_scale) */

/**
 * @brief RiftTunnelGetGeometry - the geometry of the tunnel scene as built: the same numbers the scene placed its
 * particles with, so monitors need not re-read the -rift_tunnel_* options.
 *
 * An error unless the Rift's scene is RIFTSCENETUNNEL and RiftSetUp() has run it.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp() with the tunnel scene
 * @param[out] geo  the geometry
 *
 * @par Options Database Keys
 * - `-rift_tunnel_*` - the scene's options (RIFTSCENETUNNEL)
 *
 * @par Level
 * intermediate
 *
 * @see RIFTSCENETUNNEL, RiftTunnelInOpening(), RiftTunnelInCave()
 */
PetscErrorCode RiftTunnelGetGeometry(Rift rift, RiftTunnelGeometry *geo)
{
  TunnelScene *ts = NULL;
  PetscBool    is;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscValidPointer(geo, 2);
  PetscCall(PetscStrcmp(rift->scenetype, RIFTSCENETUNNEL, &is));
  if (is) PetscCall(RiftSceneGetContext(rift, &ts));
  PetscCheck(is && ts, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "RiftTunnelGetGeometry: the Rift has no tunnel scene set up (use -rift_scene tunnel and call RiftSetUp first)");
  *geo = ts->geo;
  PetscFunctionReturn(0);
}
