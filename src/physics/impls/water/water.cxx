/* delta-WCSPH water (docs/physics.md §4): Tait EOS, continuity with density diffusion
   (Molteni & Colagrossi 2009, or Fourtakas et al. 2019), momentum with Monaghan artificial
   viscosity, optional XSPH; the water-wall pairs use the wall pressure of the wall module. */
#include <rift/private/riftsimd.h>
#include "waterimpl.h"
#include <cmath>

typedef enum { WATER_DIFF_NONE, WATER_DIFF_MOLTENI, WATER_DIFF_FOURTAKAS } WaterDiffusion;
static const char *const WaterDiffusions[] = {"none", "molteni", "fourtakas", "WaterDiffusion", "WATER_DIFF_", NULL};

typedef struct {
  PetscReal      rho0, c0, gamma, alpha, beta, delta, xsph;
  WaterDiffusion diffusion;
  PetscReal      rhomin, rhomax; /* admissible density range, in units of rho0 */
  PetscInt       aux_p, aux_wall; /* pressure; wall state [rho_w, v_w] (or -1) */
  PetscBool      scalar;          /* the scalar pair loop instead of the vectorised one (-rift_water_scalar_loop) */
  PetscReal      damping;         /* a -= c v, in the relaxation pre-stage only (docs/starts.md) */
  PetscReal      pfloor;          /* cavitation: the EOS pressure is not taken below it (Pa; -PETSC_MAX_REAL: none) */
  PetscInt       userset;         /* settings a program made before the scene (RiftSettingFromScene_Private) */
} Water;

/* Tait EOS and its inverse (docs/physics.md §4 and §5) */
static inline PetscReal TaitP(const Water *w, PetscReal rho)
{
  const PetscReal r = rho / w->rho0;
  return w->c0 * w->c0 * w->rho0 / w->gamma * (std::pow(r, w->gamma) - 1.0);
}
static inline PetscReal TaitRho(const Water *w, PetscReal p)
{
  const PetscReal base = 1.0 + w->gamma * p / (w->c0 * w->c0 * w->rho0);
  return w->rho0 * std::pow(PetscMax(base, 1e-3), 1.0 / w->gamma);
}

/* the water module's type-specific settings, composed on the module */
static PetscErrorCode RiftWaterSetReference_Water(RiftPhysics p, PetscReal rho0, PetscReal c0)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  PetscCheck(rho0 > 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Water reference density %g must be positive", (double)rho0);
  PetscCheck(c0 > 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Water sound speed %g must be positive", (double)c0);
  if (!RiftSettingFromScene_Private(p->rift, &w->userset, 1)) w->rho0 = rho0, w->c0 = c0;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftWaterGetReference_Water(RiftPhysics p, PetscReal *rho0, PetscReal *c0)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  if (rho0) *rho0 = w->rho0;
  if (c0) *c0 = w->c0;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftWaterSetPressureFloor_Water(RiftPhysics p, PetscReal pfloor)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  PetscCheck(pfloor <= 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Pressure floor %g Pa must not be positive: it bounds the tension of the water (minus the atmosphere's pressure is a vacuum)", (double)pfloor);
  if (!RiftSettingFromScene_Private(p->rift, &w->userset, 4)) w->pfloor = pfloor;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftWaterSetViscosity_Water(RiftPhysics p, PetscReal alpha, PetscReal beta)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  PetscCheck(alpha >= 0 && beta >= 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Artificial viscosity alpha %g and beta %g must be non-negative", (double)alpha, (double)beta);
  if (!RiftSettingFromScene_Private(p->rift, &w->userset, 2)) w->alpha = alpha, w->beta = beta;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftWaterSetReference - the scene's reference density rho0 and artificial sound speed c0 of the water
 * (delta-WCSPH, docs/physics.md §4).
 *
 * c0 sets the water's compressibility: choose c0 >= 10 times the largest expected speed and c0^2 >= 100 P/rho0 for
 * the largest pressure P, so the density varies by about 1 %.  Without a call the water module takes rho0 = 1000 kg/m^3
 * and needs -rift_water_c0.  The options, read in RiftSetUp() after the scene, override both.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] rho0 reference density (kg/m^3), positive
 * @param[in] c0   artificial sound speed (m/s), positive
 *
 * @par Options Database Keys
 * - `-rift_water_rho0 <the scene's, else 1000>` - overrides rho0
 * - `-rift_water_c0 <the scene's>` - overrides c0
 * - `-rift_water_gamma <7>` - the exponent of the Tait equation of state
 *
 * @par Level
 * intermediate
 *
 * @see RiftWaterGetReference(), RiftWaterSetViscosity(), RIFTPHYSICSWATER
 */
PetscErrorCode RiftWaterSetReference(Rift rift, PetscReal rho0, PetscReal c0)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSWATER, "RiftWaterSetReference", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftWaterSetReference_C", (RiftPhysics, PetscReal, PetscReal), (p, rho0, c0));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftWaterSetPressureFloor - the scene's cavitation floor of the water pressure (docs/physics.md §4).
 *
 * The Tait equation lets weakly compressible water pull with a tension of order rho0 c0^2/gamma times its density
 * deficit (tens of MPa at 22 % below rho0 with c0 = 519 m/s), which real water cannot sustain: it cavitates once its
 * absolute pressure reaches the vapour pressure, about minus the atmosphere's in gauge terms.  With a floor the
 * pressure that enters the momentum equation, the walls and the coupling is max(P_Tait, floor); the density itself
 * is not changed.  Without a call there is no floor.
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift   the Rift, in the scene
 * @param[in] pfloor the lowest (gauge) pressure in Pa, not positive (-101325: a vacuum under one atmosphere)
 *
 * @par Options Database Keys
 * - `-rift_water_pressure_floor <none>` - overrides it (Pa; a very large negative value: none)
 *
 * @par Level
 * intermediate
 *
 * @see RiftWaterSetReference(), RIFTPHYSICSWATER, RIFTSCENETUNNEL
 */
PetscErrorCode RiftWaterSetPressureFloor(Rift rift, PetscReal pfloor)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSWATER, "RiftWaterSetPressureFloor", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftWaterSetPressureFloor_C", (RiftPhysics, PetscReal), (p, pfloor));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftWaterSetViscosity - the scene's artificial viscosity of the water (Monaghan 1992: alpha, beta).
 *
 * Without a call the water module uses alpha = 0.02, beta = 0.  The options override it.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift  the Rift, in the scene
 * @param[in] alpha the linear coefficient, non-negative
 * @param[in] beta  the quadratic coefficient, non-negative
 *
 * @par Options Database Keys
 * - `-rift_water_alpha <0.02>` - overrides alpha
 * - `-rift_water_beta <0>` - overrides beta
 *
 * @par Level
 * intermediate
 *
 * @see RiftWaterSetReference(), RIFTPHYSICSWATER
 */
PetscErrorCode RiftWaterSetViscosity(Rift rift, PetscReal alpha, PetscReal beta)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSWATER, "RiftWaterSetViscosity", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftWaterSetViscosity_C", (RiftPhysics, PetscReal, PetscReal), (p, alpha, beta));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftWaterGetReference - the water's reference density and sound speed: the scene's before RiftSetUp(),
 * those in effect (options applied) after it.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] rho0 reference density (kg/m^3) (or NULL)
 * @param[out] c0   artificial sound speed (m/s) (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_water_rho0`, `-rift_water_c0` - see RiftWaterSetReference()
 *
 * @par Level
 * intermediate
 *
 * @see RiftWaterSetReference()
 */
PetscErrorCode RiftWaterGetReference(Rift rift, PetscReal *rho0, PetscReal *c0)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(RiftGetPhysics(rift, RIFTPHYSICSWATER, &p));
  if (!p) { /* no water: zeros, so that a program can ask any scene */
    if (rho0) *rho0 = 0;
    if (c0) *c0 = 0;
    PetscFunctionReturn(0);
  }
  PetscUseMethod(p, "RiftWaterGetReference_C", (RiftPhysics, PetscReal *, PetscReal *), (p, rho0, c0));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_Water(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Water   *w    = (Water *)p->data;
  Rift     rift = p->rift;
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift water (delta-WCSPH) options");
  PetscCall(PetscOptionsReal("-rift_water_rho0", "Reference density of water (kg/m^3)", "RiftWaterSetReference", w->rho0, &w->rho0, NULL));
  PetscCheck(w->rho0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_rho0 %g must be positive: it is the water density in kg/m^3", (double)w->rho0);
  PetscCall(PetscOptionsReal("-rift_water_c0", "Artificial sound speed (m/s); >= 10 x the largest expected speed", "RiftWaterSetReference", w->c0, &w->c0, NULL));
  PetscCheck(w->c0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_c0 %g must be positive (choose >= 10 x the largest expected speed)", (double)w->c0);
  PetscCall(PetscOptionsReal("-rift_water_gamma", "Tait exponent", "RIFTPHYSICSWATER", w->gamma, &w->gamma, NULL));
  PetscCheck(w->gamma >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_gamma %g must be >= 1", (double)w->gamma);
  PetscCall(PetscOptionsReal("-rift_water_alpha", "Artificial viscosity alpha (Monaghan 1992)", "RIFTPHYSICSWATER", w->alpha, &w->alpha, NULL));
  PetscCall(PetscOptionsReal("-rift_water_beta", "Artificial viscosity beta", "RIFTPHYSICSWATER", w->beta, &w->beta, NULL));
  PetscCheck(w->alpha >= 0 && w->beta >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Artificial viscosity alpha %g and beta %g must be non-negative", (double)w->alpha, (double)w->beta);
  PetscCall(PetscOptionsEnum("-rift_water_diffusion", "Density diffusion term", "RIFTPHYSICSWATER", WaterDiffusions, (PetscEnum)w->diffusion, (PetscEnum *)&w->diffusion, NULL));
  PetscCall(PetscOptionsReal("-rift_water_delta", "Density diffusion coefficient delta", "RIFTPHYSICSWATER", w->delta, &w->delta, NULL));
  PetscCheck(w->delta >= 0 && w->delta <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_delta %g must lie in [0, 1] (0.1 is usual)", (double)w->delta);
  PetscCall(PetscOptionsReal("-rift_water_xsph", "XSPH coefficient epsilon (0: off)", "RIFTPHYSICSWATER", w->xsph, &w->xsph, NULL));
  PetscCheck(w->xsph >= 0 && w->xsph <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_xsph %g must lie in [0, 1]", (double)w->xsph);
  PetscCall(PetscOptionsReal("-rift_water_pressure_floor", "Cavitation floor of the water's gauge pressure (Pa; the EOS pressure is not taken below it; -1.79769e+308: none)", "RiftWaterSetPressureFloor", w->pfloor, &w->pfloor, NULL));
  PetscCheck(w->pfloor <= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_water_pressure_floor %g must not be positive (Pa; -101325 is a vacuum under one atmosphere)", (double)w->pfloor);
  PetscCall(PetscOptionsBool("-rift_water_scalar_loop", "The scalar water pair loop instead of the vectorised one (the same sums in another order; for comparison)", "RIFTPHYSICSWATER", w->scalar, &w->scalar, NULL));
  PetscOptionsHeadEnd();
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUp_Water(RiftPhysics p)
{
  Water *w    = (Water *)p->data;
  Rift   rift = p->rift;

  PetscFunctionBegin;
  PetscCall(RiftStateAddComponent(rift, "density", 1, &rift->rhooff));
  PetscCall(RiftFieldRegister(rift, "pressure", 1, RIFT_FIELD_WRITTEN, &w->aux_p));
  rift->aux_pressure                              = w->aux_p;
  rift->mobile[RIFT_PHASE_WATER]                  = PETSC_TRUE;
  rift->phase_rho0[RIFT_PHASE_WATER]              = w->rho0;
  rift->pairs[RIFT_PHASE_WATER][RIFT_PHASE_WATER] = PETSC_TRUE;
  w->aux_wall                                     = -1;
  PetscFunctionReturn(0);
}

/* density from the staged initial pressure through the inverse EOS (docs/physics.md §5) */
static PetscErrorCode Initialize_Water(RiftPhysics p)
{
  Water     *w    = (Water *)p->data;
  Rift       rift = p->rift;
  PetscReal *x;

  PetscFunctionBegin;
  PetscCall(VecGetArray(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) x[i * rift->bs + rift->rhooff] = rift->st->phase[i] == RIFT_PHASE_WATER ? TaitRho(w, rift->st->staged[i].p0) : w->rho0;
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscCall(RiftFieldFind(rift, "wallstate", &w->aux_wall));
  PetscFunctionReturn(0);
}

/* pressure from the EOS: P/rho^2 into the pair-loop copy, P into the output array */
static PetscErrorCode Prepare_Water(RiftPhysics p)
{
  Water          *w    = (Water *)p->data;
  Rift            rift = p->rift;
  PetscReal      *P    = RiftFieldArray(rift, w->aux_p);
  const PetscInt  n = rift->nlocal + rift->nghost, D = rift->dim, HS = RIFT_HOT(D);
  PetscReal      *hot  = rift->st->hot.data();
  const PetscInt *perm = rift->st->perm.data(), *hph = rift->st->hph.data();

  PetscFunctionBegin;
  for (PetscInt k = 0; k < n; k++) {
    PetscReal *hk = hot + k * HS;
    if (hph[k] != RIFT_PHASE_WATER) continue;
    const PetscReal r = hk[RIFT_HOT_RHO(D)], p = PetscMax(TaitP(w, r), w->pfloor); /* cavitation (RiftWaterSetPressureFloor) */
    hk[RIFT_HOT_P(D)] = p / (r * r);
    P[perm[k]]        = p;
  }
  PetscFunctionReturn(0);
}

#if defined(RIFT_AVX2)
/* The water-water sums of one particle in two dimensions with AVX2: four neighbours per step, each neighbour's
   pair-loop row (x, y, vx, vy | rho, P/rho^2, V, m) loaded as two 256-bit halves and turned into columns in
   registers, the tail padded with the phantom particle (no mass, far away).  The branch-free kernels give exact
   zeros beyond the support, so only coincident particles need a mask; one square root and one division per pair
   (1/r, 1/(r^2 + eta^2) and 1/(rho_a + rho_b) from 1/(r (r^2 + eta^2)(rho_a + rho_b))).  The four lanes are added
   in order at the end: a fixed order, so the answer does not depend on the rank layout. */
template <class K, bool DIFF, bool FOUR, bool XS>
static inline void WaterPairsAVX2(const PetscReal *hot, const PetscInt *nbr, PetscInt k0, PetscInt k1, PetscInt phantom, const PetscReal *ya, const PetscReal *c, PetscReal acc[2], PetscReal xs[2], PetscReal *drho)
{
  /* c: h, 1/h, eta^2, f0, f1, rc^2, alpha c0, beta, dcoef, hfac g_x, hfac g_y, eps */
  const __m256d vh = _mm256_set1_pd(c[0]), vih = _mm256_set1_pd(c[1]), veta2 = _mm256_set1_pd(c[2]), vf0 = _mm256_set1_pd(c[3]), vf1 = _mm256_set1_pd(c[4]), vrc2 = _mm256_set1_pd(c[5]);
  const __m256d vac = _mm256_set1_pd(c[6]), vbeta = _mm256_set1_pd(c[7]), vdc = _mm256_set1_pd(c[8]), hgx = _mm256_set1_pd(c[9]), hgy = _mm256_set1_pd(c[10]), veps2 = _mm256_set1_pd(2.0 * c[11]);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), far = _mm256_set1_pd(4.0 * c[5]);
  const __m256d xa = _mm256_set1_pd(ya[0]), yA = _mm256_set1_pd(ya[1]), vxa = _mm256_set1_pd(ya[2]), vya = _mm256_set1_pd(ya[3]), ra = _mm256_set1_pd(ya[4]), pa = _mm256_set1_pd(ya[5]);
  __m256d ax = zero, ay = zero, dr = zero, sx = zero, sy = zero;
  for (PetscInt k = k0; k < k1; k += 4) {
    const PetscInt b0 = nbr[k], b1 = k + 1 < k1 ? nbr[k + 1] : phantom, b2 = k + 2 < k1 ? nbr[k + 2] : phantom, b3 = k + 3 < k1 ? nbr[k + 3] : phantom;
    __m256d        P[4], Q[4];
    Transpose4(_mm256_loadu_pd(hot + (size_t)b0 * 8), _mm256_loadu_pd(hot + (size_t)b1 * 8), _mm256_loadu_pd(hot + (size_t)b2 * 8), _mm256_loadu_pd(hot + (size_t)b3 * 8), P);
    const __m256d dx = xa - P[0], dy = yA - P[1], r2 = dx * dx + dy * dy;
    if (_mm256_movemask_pd(_mm256_cmp_pd(r2, vrc2, _CMP_LT_OQ)) == 0) continue; /* wholly beyond the support: exact zeros */
    Transpose4(_mm256_loadu_pd(hot + (size_t)b0 * 8 + 4), _mm256_loadu_pd(hot + (size_t)b1 * 8 + 4), _mm256_loadu_pd(hot + (size_t)b2 * 8 + 4), _mm256_loadu_pd(hot + (size_t)b3 * 8 + 4), Q);
    const __m256d rs2 = _mm256_blendv_pd(r2, far, _mm256_cmp_pd(r2, zero, _CMP_LE_OQ)); /* a coincident pair adds nothing */
    const __m256d dvx = vxa - P[2], dvy = vya - P[3], vdx = dvx * dx + dvy * dy;
    const __m256d rb = Q[0], pb = Q[1], Vb = Q[2], mb = Q[3];
    const __m256d rr = _mm256_sqrt_pd(rs2), rs = ra + rb, re = rs2 + veta2, inv = one / (rr * re * rs);
    __m256d       w, dw;
    WdW4<K>(rr * vih, w, dw);
    const __m256d dWr = dw * vf1 * re * rs * inv;
    const __m256d mu = vh * _mm256_min_pd(vdx, zero) * rr * rs * inv, pi = two * mu * (vbeta * mu - vac) * rr * re * inv;
    const __m256d coef = mb * (pa + pb + pi) * dWr;
    ax = ax - coef * dx, ay = ay - coef * dy, dr = dr + mb * vdx * dWr;
    if (DIFF) {
      __m256d d = ra - rb;
      if (FOUR) d = d - (hgx * dx + hgy * dy);
      dr = dr + vdc * Vb * d * rs2 * dWr * rr * rs * inv;
    }
    if (XS) {
      const __m256d Wab = w * vf0 * veps2 * mb * rr * re * inv; /* eps W m_b / (0.5 (rho_a + rho_b)) */
      sx = sx - Wab * dvx, sy = sy - Wab * dvy;
    }
  }
  alignas(32) PetscReal t[5][4];
  const __m256d all[5] = {ax, ay, dr, sx, sy};
  PetscReal     sum[5];
  for (PetscInt q = 0; q < 5; q++) { /* the lanes in order */
    _mm256_store_pd(t[q], all[q]);
    sum[q] = ((t[q][0] + t[q][1]) + t[q][2]) + t[q][3];
  }
  acc[0] += sum[0], acc[1] += sum[1], *drho += sum[2], xs[0] += sum[3], xs[1] += sum[4];
}
#endif

/* One gather loop per owned water particle a over its water and wall neighbours b (docs/physics.md §4):
     drho_a/dt = sum_b m_b v_ab.grad W_ab + 2 delta h c0 sum_b (m_b/rho_b) psi_ab (x_ab.grad W_ab)/(r^2 + 0.01 h^2)
     dv_a/dt   = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad W_ab
   psi_ab = rho_a - rho_b (Molteni-Colagrossi) minus its hydrostatic part (Fourtakas).  AVX: the water-water
   sums by WaterPairsAVX2 (2D, kernels with WdW; DIFF, FOUR, XS its switches), else the scalar loop below. */
template <int D, class K, bool AVX, bool DIFF, bool FOUR, bool XS>
static PetscErrorCode RHS_Water_Loop(Rift rift, const Water *w)
{
  const PetscInt   bs = rift->bs, xo = rift->xoff, vo = rift->voff, ro = rift->rhooff, nall = rift->nlocal + rift->nghost;
  const PetscInt   HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HP = RIFT_HOT_P(D), HM = RIFT_HOT_M(D), HVL = RIFT_HOT_VOL(D);
  const PetscReal *hot = rift->st->hot.data();
  const PetscReal *WS  = w->aux_wall >= 0 ? RiftFieldArray(rift, w->aux_wall) : NULL; /* packed: [v_w(D), noslip] */
  PetscReal       *F   = rift->F;
  const PetscInt  *perm = rift->st->perm.data(), *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data();
  const PetscReal  h = rift->hph[RIFT_PHASE_WATER], ih = 1.0 / h, rcw = rift->kernel.f.support * h, rc2 = rcw * rcw, eta2 = 0.01 * h * h; /* walls share the water's h */
  const PetscReal  f0 = 1.0 / std::pow(h, (PetscReal)D), f1 = f0 / h;
  const PetscReal  alpha = w->alpha, beta = w->beta, c0 = w->c0, rho0 = w->rho0;
  const PetscReal  dcoef = w->diffusion == WATER_DIFF_NONE ? 0.0 : 2.0 * w->delta * h * c0, eps = w->xsph;
  const PetscBool  fourtakas = (PetscBool)(w->diffusion == WATER_DIFF_FOURTAKAS);
  const PetscReal  hfac = rho0 / (c0 * c0);
  PetscReal        g[3] = {0, 0, 0}, sigmax = 0;
  const PetscInt   NP = RIFT_NUM_PHASES;
  const std::vector<PetscInt> &own = rift->st->nb.owned[RIFT_PHASE_WATER];

  PetscFunctionBegin;
  for (PetscInt d = 0; d < D; d++) g[d] = rift->g[d];
  const PetscReal cv[12] = {h, ih, eta2, f0, f1, rc2, alpha * c0, beta, dcoef, hfac * g[0], hfac * g[1], eps};
  (void)cv;
  for (const PetscInt a : own) {
    const PetscReal *ya = hot + a * HS;
    const PetscReal ra = ya[HR], pa = ya[HP]; /* P_a / rho_a^2 */
    PetscReal       acc[D], xs[D], drho = 0, v2 = 0;
    for (PetscInt d = 0; d < D; d++) acc[d] = xs[d] = 0, v2 += ya[HV + d] * ya[HV + d];
    /* water - water */
#if defined(RIFT_AVX2)
    if constexpr (AVX && D == 2) WaterPairsAVX2<K, DIFF, FOUR, XS>(hot, nbr, off[a * NP + RIFT_PHASE_WATER], off[a * NP + RIFT_PHASE_WATER + 1], nall, ya, cv, acc, xs, &drho);
    else
#endif
    for (PetscInt k = off[a * NP + RIFT_PHASE_WATER]; k < off[a * NP + RIFT_PHASE_WATER + 1]; k++) {
      const PetscReal *yb = hot + nbr[k] * HS;
      PetscReal        dx[D], dv[D], r2 = 0, vdx = 0;
      for (PetscInt d = 0; d < D; d++) {
        dx[d] = ya[d] - yb[d];
        dv[d] = ya[HV + d] - yb[HV + d];
        r2 += dx[d] * dx[d];
        vdx += dv[d] * dx[d];
      }
      if (r2 >= rc2 || r2 <= 0) continue;
      const PetscReal r = std::sqrt(r2), dWr = K::dW(r * ih) * f1 / r; /* grad W = dWr x_ab */
      const PetscReal rb = yb[HR], mb = yb[HM], ie = 1.0 / (r2 + eta2);
      /* Monaghan viscosity for approaching pairs only; a select, not a branch: in a disordered flow
         the sign of v_ab.x_ab is a coin toss the branch predictor loses */
      const PetscReal mu   = h * PetscMin(vdx, 0.0) * ie;
      const PetscReal pi   = 2.0 * (-alpha * c0 * mu + beta * mu * mu) / (ra + rb);
      const PetscReal coef = mb * (pa + yb[HP] + pi) * dWr;
      for (PetscInt d = 0; d < D; d++) acc[d] -= coef * dx[d];
      drho += mb * vdx * dWr;
      if (dcoef > 0) {
        PetscReal dr = ra - rb;
        if (fourtakas) { /* remove the hydrostatic part rho_a^H - rho_b^H = rho0 g.x_ab / c0^2 (linearised Tait) */
          PetscReal gx = 0;
          for (PetscInt d = 0; d < D; d++) gx += g[d] * dx[d];
          dr -= hfac * gx;
        }
        drho += dcoef * yb[HVL] * dr * r2 * dWr * ie; /* V_b = m_b / rho_b */
      }
      if (eps > 0) {
        const PetscReal Wab = K::W(r * ih) * f0 * eps * mb / (0.5 * (ra + rb));
        for (PetscInt d = 0; d < D; d++) xs[d] -= Wab * dv[d];
      }
    }
    /* water - wall: the wall carries the Adami pressure and density of the wall module */
    if (WS)
      for (PetscInt k = off[a * NP + RIFT_PHASE_WALL]; k < off[a * NP + RIFT_PHASE_WALL + 1]; k++) {
        const PetscInt   b  = nbr[k];
        const PetscReal *yb = hot + b * HS, *ws = WS + b * (D + 1);
        PetscReal        dx[D], r2 = 0, vdx = 0, vdxv = 0;
        for (PetscInt d = 0; d < D; d++) {
          dx[d] = ya[d] - yb[d];
          r2 += dx[d] * dx[d];
          vdx += (ya[HV + d] - yb[HV + d]) * dx[d];
          vdxv += (ya[HV + d] - ws[d]) * dx[d];
        }
        if (r2 >= rc2 || r2 <= 0) continue;
        const PetscReal r = std::sqrt(r2), dWr = K::dW(r * ih) * f1 / r;
        const PetscReal rb = yb[HR], mb = yb[HM];
        PetscReal       pi = 0;
        if (ws[D] > 0 && vdxv < 0) { /* no-slip: viscosity with the extrapolated wall velocity */
          const PetscReal mu = h * vdxv / (r2 + eta2);
          pi                 = 2.0 * (-alpha * c0 * mu + beta * mu * mu) / (ra + rb);
        }
        const PetscReal coef = mb * (pa + yb[HP] + pi) * dWr;
        for (PetscInt d = 0; d < D; d++) acc[d] -= coef * dx[d];
        drho += mb * vdx * dWr;
      }
    PetscReal *fa = F + perm[a] * bs;
    for (PetscInt d = 0; d < D; d++) {
      fa[vo + d] += acc[d] - w->damping * ya[HV + d];
      fa[xo + d] += xs[d];
    }
    fa[ro] += drho;
    const PetscReal ca = c0 * std::pow(ra / rho0, 0.5 * (w->gamma - 1.0)); /* Tait sound speed */
    sigmax             = PetscMax(sigmax, ca + std::sqrt(v2));
  }
  rift->maxsignal[RIFT_PHASE_WATER] = PetscMax(rift->maxsignal[RIFT_PHASE_WATER], sigmax);
  /* pair work for -log_view (about 40 flops per listed pair, counted at the list build): its
     max/min ratio over ranks is the load imbalance */
  PetscCall(PetscLogFlops(40.0 * (PetscLogDouble)rift->st->nb.npairs_water));
  /* Monaghan's equivalent kinematic viscosity nu = alpha h c / (2 (D + 2)) */
  rift->maxvisc[RIFT_PHASE_WATER] = PetscMax(rift->maxvisc[RIFT_PHASE_WATER], alpha * h * c0 / (2.0 * (D + 2)));
  PetscFunctionReturn(0);
}

/* the loop compiled for each combination of the per-pair switches (no test inside the vectorised loop) */
template <int D, class K>
static PetscErrorCode RHS_Water_Select(Rift rift, const Water *w)
{
  PetscFunctionBegin;
#if defined(RIFT_AVX2)
  if constexpr (D == 2 && K::simd) {
    if (!w->scalar) { /* the AVX2 loop (docs/performance.md) */
      const bool diff = w->diffusion != WATER_DIFF_NONE, four = w->diffusion == WATER_DIFF_FOURTAKAS, xs = w->xsph > 0;
      if (four && xs) PetscCall(RHS_Water_Loop<D, K, true, true, true, true>(rift, w));
      else if (four) PetscCall(RHS_Water_Loop<D, K, true, true, true, false>(rift, w));
      else if (diff && xs) PetscCall(RHS_Water_Loop<D, K, true, true, false, true>(rift, w));
      else if (diff) PetscCall(RHS_Water_Loop<D, K, true, true, false, false>(rift, w));
      else if (xs) PetscCall(RHS_Water_Loop<D, K, true, false, false, true>(rift, w));
      else PetscCall(RHS_Water_Loop<D, K, true, false, false, false>(rift, w));
      PetscFunctionReturn(0);
    }
  }
#endif
  PetscCall(RHS_Water_Loop<D, K, false, false, false, false>(rift, w));
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Water(RiftPhysics p)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  RIFT_DISPATCH(p->rift, RHS_Water_Select, p->rift, w);
  PetscFunctionReturn(0);
}

/* docs/physics.md §6: a water density outside [0.5, 2] rho0 stops the run */
static PetscErrorCode PostStep_Water(RiftPhysics p)
{
  Water           *w    = (Water *)p->data;
  Rift             rift = p->rift;
  const PetscReal *x;
  PetscInt         bad = -1, step;
  char             msg[256];

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal && bad < 0; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_WATER) continue;
    const PetscReal r = x[i * rift->bs + rift->rhooff] / w->rho0;
    if (!(r >= w->rhomin && r <= w->rhomax)) bad = i;
  }
  PetscCall(RiftGetStepNumber(rift, &step));
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "has a density outside [%g, %g] rho0 (the flow is too fast for c0 = %g: raise -rift_water_c0 or lower -rift_cfl)", (double)w->rhomin, (double)w->rhomax, (double)w->c0));
  PetscCall(RiftParticleError(rift, bad, bad >= 0 ? x + bad * rift->bs + rift->xoff : NULL, PETSC_ERR_NOT_CONVERGED, msg, step));
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscFunctionReturn(0);
}

/* the relaxation pre-stage (docs/starts.md): the water is damped too, so that it settles into its hydrostatic
   state on the relaxed rock */
static PetscErrorCode PreStage_Water(RiftPhysics p, PetscBool on, PetscReal c)
{
  PetscFunctionBegin;
  ((Water *)p->data)->damping = on ? c : 0.0;
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Water(RiftPhysics p, PetscViewer viewer)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "water: rho0 %g, c0 %g, gamma %g, viscosity alpha %g beta %g, diffusion %s (delta %g), XSPH %g\n", (double)w->rho0, (double)w->c0, (double)w->gamma, (double)w->alpha, (double)w->beta, WaterDiffusions[w->diffusion], (double)w->delta, (double)w->xsph));
  if (w->pfloor > -PETSC_MAX_REAL) PetscCall(PetscViewerASCIIPrintf(viewer, "water: pressure floor %g Pa (cavitation: the EOS pressure is not taken below it)\n", (double)w->pfloor));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Water(RiftPhysics p)
{
  PetscFunctionBegin;
  for (const char *name : {"RiftWaterSetReference_C", "RiftWaterGetReference_C", "RiftWaterSetViscosity_C", "RiftWaterSetPressureFloor_C"}) PetscCall(PetscObjectComposeFunction((PetscObject)p, name, NULL));
  PetscCall(PetscFree(p->data));
  PetscFunctionReturn(0);
}

/* the wall module needs the EOS */
PETSC_INTERN PetscErrorCode RiftWaterDensityFromPressure(RiftPhysics p, PetscReal P, PetscReal *rho)
{
  PetscFunctionBegin;
  *rho = TaitRho((Water *)p->data, P);
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSWATER
 * @brief RIFTPHYSICSWATER - "water": weakly compressible water, delta-WCSPH (docs/physics.md §4).
 *
 * The Tait equation of state P = c0^2 rho0/gamma ((rho/rho0)^gamma - 1), the continuity equation with density
 * diffusion (Fourtakas et al. 2019 by default, or Molteni & Colagrossi 2009), momentum with Monaghan's artificial
 * viscosity, optional XSPH; water-wall pairs use the wall pressure of the wall module (RIFTPHYSICSWALL).  It adds the
 * state component "density" and the field "pressure" (RiftGetPressures()), and stops the run when a water density
 * leaves [0.5, 2] rho0 (the flow is too fast for c0).  In the relaxation pre-stage the water is damped too (or held,
 * RiftSetRelaxationWater()).  A scene sets rho0, c0 (RiftWaterSetReference()) and the viscosity
 * (RiftWaterSetViscosity()); the options override them.
 *
 * @par Options Database Keys
 * - `-rift_water_rho0 <the scene's, else 1000>` - reference density (kg/m^3)
 * - `-rift_water_c0 <the scene's>` - artificial sound speed (m/s), >= 10 times the largest speed
 * - `-rift_water_gamma <7>` - Tait exponent, >= 1
 * - `-rift_water_alpha <the scene's, else 0.02>` - artificial viscosity alpha
 * - `-rift_water_beta <the scene's, else 0>` - artificial viscosity beta
 * - `-rift_water_diffusion <fourtakas>` - density diffusion: none, molteni or fourtakas
 * - `-rift_water_delta <0.1>` - density diffusion coefficient delta, in [0, 1]
 * - `-rift_water_xsph <0>` - XSPH coefficient epsilon, in [0, 1] (0: off)
 * - `-rift_water_scalar_loop <false>` - the scalar pair loop instead of the vectorised one (the same sums in another order)
 *
 * @par Level
 * intermediate
 *
 * @see RiftWaterSetReference(), RiftWaterSetViscosity(), RIFTPHYSICSWALL, RIFTPHYSICSCOUPLING, RiftAddPhysics()
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Water(RiftPhysics p)
{
  Water *w;

  PetscFunctionBegin;
  PetscCall(PetscNew(&w));
  w->rho0      = 1000;
  w->gamma     = 7;
  w->alpha     = 0.02;
  w->beta      = 0;
  w->delta     = 0.1;
  w->diffusion = WATER_DIFF_FOURTAKAS;
  w->xsph      = 0;
  w->rhomin    = 0.5;
  w->rhomax    = 2.0;
  w->pfloor    = -PETSC_MAX_REAL;
  w->aux_p     = -1;
  w->aux_wall  = -1;
  p->data      = w;
  PetscCall(RiftPhysicsSetRunAfter(p, RIFTPHYSICSGRAVITY)); /* its accelerations add to gravity's */
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftWaterSetReference_C", RiftWaterSetReference_Water));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftWaterGetReference_C", RiftWaterGetReference_Water));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftWaterSetViscosity_C", RiftWaterSetViscosity_Water));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftWaterSetPressureFloor_C", RiftWaterSetPressureFloor_Water));
  p->ops->setfromoptions = SetFromOptions_Water;
  p->ops->setup          = SetUp_Water;
  p->ops->initialize     = Initialize_Water;
  p->ops->prepare        = Prepare_Water;
  p->ops->rhs            = RHS_Water;
  p->ops->poststep       = PostStep_Water;
  p->ops->view           = View_Water;
  p->ops->prestage       = PreStage_Water;
  p->ops->destroy        = Destroy_Water;
  PetscFunctionReturn(0);
}

/* the coupling module uses the water's EOS and viscosity */
PETSC_INTERN PetscErrorCode RiftWaterGetParameters_Private(RiftPhysics p, PetscReal *rho0, PetscReal *c0, PetscReal *alpha, PetscReal *beta)
{
  Water *w = (Water *)p->data;

  PetscFunctionBegin;
  *rho0 = w->rho0, *c0 = w->c0, *alpha = w->alpha, *beta = w->beta;
  PetscFunctionReturn(0);
}
