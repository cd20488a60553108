/* Contact between broken rock particles (DP), and between different bodies (docs/physics.md §3):
   normal penalty F_n = k_n U_n A n with optional damping -eta_n (v_ab.n) n,
   eta_n = 2 zeta sqrt(m_eff k_n A), and an incremental tangential spring capped by Coulomb,
     dF_s/dt = -k_s A v_t,   |F_s| <= mu |F_n|.
   A pair is in contact when it is not kernel-bonded (RiftRockBonded: both intact, same body, not across a
   pre-cut of RiftRockAddCut, not hidden by broken rock between them) and closer
   than r_c = 2 R (R the contact radius, default dp/2).

   The tangential spring is history on the pair.  It lives in the sparse pair store "contact" (RiftPairStore),
   one entry [F_s (dim), r (dim)] per owned particle and partner global id, so it migrates, reorders and
   restarts with the particle and costs nothing where nothing touches.  Pairs are gathers from both sides:
   partner b's entry holds exactly -F_s (negation is exact), so the forces stay equal and opposite without
   communication.  The module integrates the springs itself, as the kick-drift-kick integrator would if they
   were in the state: r is the rate of the last right-hand side of the previous step, a right-hand side at the
   end of the step sees F_s + dt r (two half kicks), and after the step F_s += dt/2 (r + r_new).  Then the
   entries of pairs that separated are dropped, every spring is turned into the current tangent plane (its
   magnitude kept) and capped (sliding), and new contacts get an entry. */
#include "../rock/rockimpl.h"
#include <petsc/private/tsimpl.h>
#include <cmath>

typedef struct {
  PetscReal kn, ks, friction, mu, zeta, rfac, cdt;
  PetscInt  nslot, ps;  /* most contacts a particle may have (a bound); the pair store */
  Rock     *rock;
  PetscReal A, rcon;    /* contact length (area in 3D) and distance */
  /* scratch of the last rhs, by pair entry: active, rate r_new, cap mu |F_n| and normal */
  std::vector<char>      act;
  std::vector<PetscReal> rnew, cap, nrm;
  std::vector<std::pair<PetscInt, PetscInt64>> fresh; /* (local index, partner gid) without an entry */
  PetscReal energy;                                   /* local, last rhs */
  PetscReal mmin;
  PetscReal hdt;       /* half the step of the last end-of-step rhs (-1: none since the last step) */
  PetscBool startrhs;  /* the last rhs was at the start of a step (the integrator's first rates) */
  /* candidates (packed indices): the owned rock particles that may touch something, broken or with an unbonded
     rock neighbour in their list; made again at a list build and when a particle broke */
  std::vector<PetscInt> cand;
  PetscInt              cand_builds, cand_broken;
  PetscInt userset; /* settings a program made before the scene (RiftSettingFromScene_Private) */
} Contact;

/* the contact module's type-specific settings, composed on the module */
static PetscErrorCode RiftContactSetParameters_Contact(RiftPhysics p, PetscReal kn, PetscReal fric)
{
  Contact *c = (Contact *)p->data;

  PetscFunctionBegin;
  PetscCheck(kn > 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Contact stiffness k_n %g must be positive (Pa/m)", (double)kn);
  PetscCheck(fric >= 0 && fric < 90, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Contact friction angle %g must lie in [0, 90) degrees", (double)fric);
  if (!RiftSettingFromScene_Private(p->rift, &c->userset, 1)) c->kn = kn, c->friction = fric;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftContactSetSlots_Contact(RiftPhysics p, PetscInt nslot)
{
  Contact *c = (Contact *)p->data;

  PetscFunctionBegin;
  PetscCheck(nslot >= 1 && nslot <= 64, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Contact slots %" PetscInt_FMT " must lie in [1, 64]", nslot);
  if (!RiftSettingFromScene_Private(p->rift, &c->userset, 2)) c->nslot = nslot;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftContactSetParameters - the scene's contact stiffness and friction (docs/physics.md §3): between broken
 * particles, and between different bodies.
 *
 * The normal force is k_n U_n A, U_n the overlap and A the contact length dp (area dp^2 in 3D), with a tangential
 * spring capped by Coulomb friction mu = tan(friction).  Without a call the contact module uses 0.2 GPa/m and 35
 * degrees.  The options override both.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] kn   normal stiffness k_n (Pa/m), positive
 * @param[in] fric friction angle of the contact (degrees), in [0, 90)
 *
 * @par Options Database Keys
 * - `-rift_contact_kn <the scene's, else 2e8>` - overrides kn
 * - `-rift_contact_friction <the scene's, else 35>` - overrides fric
 * - `-rift_contact_ks <0>` - tangential stiffness (Pa/m; 0: k_n)
 * - `-rift_contact_damping <0.05>` - normal damping ratio zeta, in [0, 1]
 * - `-rift_contact_distance <1>` - contact distance 2R in units of dp, in (0, 2]
 * - `-rift_contact_cdt <0.2>` - contact time-step number, dt <= cdt sqrt(m/(k_n A))
 *
 * @par Level
 * intermediate
 *
 * @see RiftContactSetSlots(), RiftSetBody(), RIFTPHYSICSCONTACT
 */
PetscErrorCode RiftContactSetParameters(Rift rift, PetscReal kn, PetscReal fric)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSCONTACT, "RiftContactSetParameters", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftContactSetParameters_C", (RiftPhysics, PetscReal, PetscReal), (p, kn, fric));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftContactSetSlots - the scene's bound on the contacts one particle can have (the springs are stored
 * sparsely; more contacts mean particles overlap badly, and the run stops).
 *
 * Without a call the bound is 12; a crushed zone under high load may need more (the hydrofrac scene uses 16).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift  the Rift, in the scene
 * @param[in] nslot the bound, in [1, 64]
 *
 * @par Options Database Keys
 * - `-rift_contact_slots <the scene's, else 12>` - overrides it
 *
 * @par Level
 * advanced
 *
 * @see RiftContactSetParameters(), RIFTPHYSICSCONTACT
 */
PetscErrorCode RiftContactSetSlots(Rift rift, PetscInt nslot)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSCONTACT, "RiftContactSetSlots", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftContactSetSlots_C", (RiftPhysics, PetscInt), (p, nslot));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_Contact(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Contact *c    = (Contact *)p->data;
  Rift     rift = p->rift;
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift contact options");
  PetscCall(PetscOptionsReal("-rift_contact_kn", "Normal stiffness k_n (Pa/m; force = k_n overlap dp)", "RiftContactSetParameters", c->kn, &c->kn, NULL));
  if (c->ks == 0) c->ks = c->kn; /* the real default, for -help (0 given: k_n as well, below) */
  PetscCall(PetscOptionsReal("-rift_contact_ks", "Tangential stiffness k_s (Pa/m; default and 0: k_n)", "RIFTPHYSICSCONTACT", c->ks, &c->ks, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_friction", "Contact friction angle (degrees): mu = tan", "RiftContactSetParameters", c->friction, &c->friction, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_damping", "Normal damping ratio zeta", "RIFTPHYSICSCONTACT", c->zeta, &c->zeta, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_distance", "Contact distance 2R in units of dp", "RIFTPHYSICSCONTACT", c->rfac, &c->rfac, NULL));
  PetscCall(PetscOptionsInt("-rift_contact_slots", "Most contacts one particle may have (a bound: more means particles overlap badly; the springs are stored sparsely)", "RiftContactSetSlots", c->nslot, &c->nslot, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_cdt", "Contact time-step number: dt <= cdt sqrt(m/(k_n A))", "RIFTPHYSICSCONTACT", c->cdt, &c->cdt, NULL));
  PetscOptionsHeadEnd();
  PetscCheck(c->kn > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_kn %g must be positive (Pa/m)", (double)c->kn);
  PetscCheck(c->ks >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_ks %g must be non-negative (0: equal to k_n)", (double)c->ks);
  PetscCheck(c->friction >= 0 && c->friction < 90, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_friction %g must lie in [0, 90) degrees", (double)c->friction);
  PetscCheck(c->zeta >= 0 && c->zeta <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_damping %g must lie in [0, 1]", (double)c->zeta);
  PetscCheck(c->rfac > 0 && c->rfac <= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_distance %g must lie in (0, 2] dp", (double)c->rfac);
  PetscCheck(c->nslot >= 1 && c->nslot <= 64, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_slots %" PetscInt_FMT " must lie in [1, 64]", c->nslot);
  PetscCheck(c->cdt > 0 && c->cdt <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_contact_cdt %g must lie in (0, 1]", (double)c->cdt);
  if (c->ks == 0) c->ks = c->kn;
  c->mu = std::tan(c->friction * M_PI / 180.0);
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUp_Contact(RiftPhysics p)
{
  Contact *c    = (Contact *)p->data;
  Rift     rift = p->rift;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &c->rock)); /* contact acts between rock particles */
  PetscCall(RiftPairStoreRegister(rift, "contact", 2 * rift->dim, &c->ps)); /* F_s, r */
  c->A    = rift->dim == 2 ? rift->dp : rift->dp * rift->dp;
  c->rcon = c->rfac * rift->dp;
  PetscCheck(c->rcon <= rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK], PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Contact distance %g exceeds the rock's kernel support %g: the neighbour lists would miss contacts; lower -rift_contact_distance or raise -rift_h_over_dp (-rift_h_over_dp_rock)", (double)c->rcon, (double)(rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK]));
  PetscFunctionReturn(0);
}

/* The spring fs turned into the tangent plane of n, keeping its length (docs/physics.md §3), then capped
   by Coulomb at fmax; out may be fs.  Returns |out|^2. */
template <int D>
static inline PetscReal TurnAndCap(const PetscReal *fs, const PetscReal *n, PetscReal fmax, PetscReal *out)
{
  PetscReal fsn = 0, fs2 = 0, f2 = 0;
  for (PetscInt d = 0; d < D; d++) fsn += fs[d] * n[d], fs2 += fs[d] * fs[d];
  for (PetscInt d = 0; d < D; d++) out[d] = fs[d] - fsn * n[d], f2 += out[d] * out[d];
  if (f2 > 0 && f2 < fs2) {
    const PetscReal sc = std::sqrt(fs2 / f2);
    for (PetscInt d = 0; d < D; d++) out[d] *= sc;
    f2 = fs2;
  }
  if (f2 > fmax * fmax) { /* sliding */
    const PetscReal sc = fmax / std::sqrt(f2);
    for (PetscInt d = 0; d < D; d++) out[d] *= sc;
    f2 = fmax * fmax;
  }
  return f2;
}

/* Where this right-hand side sits in the step: the spring at time t is F_s + (t - t0) r, and exactly the
   kick-drift-kick's (F_s + dt/2 r) + dt/2 r at the end of a step (t = t0 + dt) */
static void SpringTime(Rift rift, Contact *c, PetscReal *hdt, PetscReal *s)
{
  TS ts = rift->ts;
  *hdt  = -1;
  *s    = 0;
  c->startrhs = PETSC_FALSE;
  if (!ts || !rift->stepping) return;
  const PetscReal t = rift->tnow, t0 = ts->ptime, dt = ts->time_step;
  if (t == t0 + dt) *hdt = 0.5 * dt;
  else if (t == t0) c->startrhs = PETSC_TRUE;
  else *s = t - t0;
}

template <int D, class K>
static PetscErrorCode RHS_Contact_Loop(Rift rift, Contact *c)
{
  const PetscInt    vo = rift->voff, bs = rift->bs, NP = RIFT_NUM_PHASES;
  const PetscInt    HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HM = RIFT_HOT_M(D);
  const PetscReal  *hot = rift->st->hot.data();
  const PetscInt   *perm = rift->st->perm.data(), *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data();
  const PetscInt   *bkey = c->rock->bkey.data(), *grp = c->rock->grp.data(), ncut = c->rock->ncut;
  const PetscReal  *cuts = rift->st->cuts.data();
  const PetscInt64 *gid  = rift->st->gid.data();
  PetscReal        *F    = rift->F;
  const PetscReal   rc2 = c->rcon * c->rcon, knA = c->kn * c->A, ksA = c->ks * c->A, mu = c->mu;
  RiftPairStore    &ps = rift->st->pairs[c->ps];
  const PetscInt    ne = ps.Size(), W = 2 * D;
  PetscReal         energy = 0, hdt, ts;

  PetscFunctionBegin;
  if (rift->st->nb.nbuilds != c->cand_builds || c->rock->nbroken != c->cand_broken) {
    c->cand.clear();
    for (const PetscInt a : rift->st->nb.owned[RIFT_PHASE_ROCK]) {
      bool may = ncut > 0 || bkey[a] < 0 || RiftRockKept(c->rock, a); /* a pre-cut's faces: every particle, its lists decide; pairs hidden before */
      for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1] && !may; k++) may = bkey[nbr[k]] != bkey[a];
      if (may) c->cand.push_back(a);
    }
    c->cand_builds = rift->st->nb.nbuilds;
    c->cand_broken = c->rock->nbroken;
  }
  SpringTime(rift, c, &hdt, &ts);
  c->hdt = hdt;
  c->act.assign(ne, 0);
  c->rnew.assign((size_t)ne * D, 0.0);
  c->cap.resize(ne);
  c->nrm.resize((size_t)ne * D);
  c->fresh.clear();
  for (const PetscInt a : c->cand) {
    const PetscInt   i  = perm[a];
    const PetscReal *ya = hot + a * HS, ma = ya[HM];
    PetscReal        force[D];
    for (PetscInt d = 0; d < D; d++) force[d] = 0;
    const bool test = ncut || RiftRockSeesBroken(c->rock, a); /* else bonded iff the keys are equal */
    for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
      const PetscInt b = nbr[k];
      const bool same = bkey[a] >= 0 && bkey[a] == bkey[b];
      if (same && !test) continue;   /* kernel-bonded */
      if (grp[a] && grp[b]) continue;                    /* two prescribed particles */
      const PetscReal *yb = hot + b * HS;
      PetscReal        dx[D], dv[D], r2 = 0;
      for (PetscInt d = 0; d < D; d++) dx[d] = ya[d] - yb[d], dv[d] = ya[HV + d] - yb[HV + d], r2 += dx[d] * dx[d];
      if (r2 >= rc2 || r2 <= 0) continue;
      if (same && RiftRockBonded<D>(c->rock, hot, cuts, a, b)) continue; /* kernel-bonded: not across a pre-cut, not hidden by a crack */
      const PetscReal r = std::sqrt(r2), Un = c->rcon - r;
      PetscReal       n[D], vn = 0;
      for (PetscInt d = 0; d < D; d++) n[d] = dx[d] / r, vn += dv[d] * n[d];
      const PetscReal mb = yb[HM], meff = ma * mb / (ma + mb);
      const PetscReal fn = PetscMax(knA * Un - 2.0 * c->zeta * std::sqrt(meff * knA) * vn, 0.0);
      /* tangential spring of this pair */
      const PetscInt e = ps.Find(i, gid[perm[b]]);
      PetscReal      ft[D], ft2 = 0;
      for (PetscInt d = 0; d < D; d++) ft[d] = 0;
      if (e >= 0) {
        const PetscReal *v = ps.val.data() + (size_t)e * W, fmax = mu * fn;
        PetscReal        fs[D];
        for (PetscInt d = 0; d < D; d++) fs[d] = hdt >= 0 ? (v[d] + hdt * v[D + d]) + hdt * v[D + d] : v[d] + ts * v[D + d];
        ft2 = TurnAndCap<D>(fs, n, fmax, ft);
        for (PetscInt d = 0; d < D; d++) c->rnew[(size_t)e * D + d] = -ksA * (dv[d] - vn * n[d]);
        c->act[e] = 1;
        c->cap[e] = fmax;
        for (PetscInt d = 0; d < D; d++) c->nrm[(size_t)e * D + d] = n[d];
      } else c->fresh.push_back({i, gid[perm[b]]});
      for (PetscInt d = 0; d < D; d++) force[d] += fn * n[d] + ft[d];
      energy += 0.25 * knA * Un * Un + 0.25 * ft2 / ksA; /* each pair is visited from both sides */
    }
    PetscReal *fa = F + (size_t)i * bs + vo;
    for (PetscInt d = 0; d < D; d++) fa[d] += force[d] / ma;
  }
  if (c->startrhs) /* the integrator's rates at the start of the step are these (first same as last) */
    for (PetscInt e = 0; e < ne; e++)
      for (PetscInt d = 0; d < D; d++) ps.val[(size_t)e * W + D + d] = c->rnew[(size_t)e * D + d];
  c->energy = energy;
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Contact(RiftPhysics p)
{
  PetscFunctionBegin;
  RIFT_DISPATCH(p->rift, RHS_Contact_Loop, p->rift, (Contact *)p->data);
  PetscFunctionReturn(0);
}

/* after the step: integrate the springs of the pairs still in contact (trapezoid, as the kick-drift-kick does),
   turn them into the current tangent plane and cap them (Coulomb sliding), drop the entries of separated pairs,
   give new contacts an entry */
static PetscErrorCode PostStep_Contact(RiftPhysics p)
{
  Contact       *c    = (Contact *)p->data;
  Rift           rift = p->rift;
  const PetscInt D = rift->dim, nl = rift->nlocal, W = 2 * D;
  RiftPairStore &ps = rift->st->pairs[c->ps];
  const PetscInt ne = ps.Size();
  PetscInt       bad = -1, step;

  PetscFunctionBegin;
  const PetscBool fresh = (PetscBool)((PetscInt)c->act.size() == ne); /* a rhs since the last migration */
  if (!fresh) c->act.assign(ne, 1), c->fresh.clear(); /* nothing to judge by: keep everything as it is */
  else {
    TS        ts  = rift->ts;
    PetscReal hdt = c->hdt >= 0 ? c->hdt : (ts ? 0.5 * (ts->ptime - ts->ptime_prev) : 0);
    for (PetscInt e = 0; e < ne; e++) {
      if (!c->act[e]) continue;
      PetscReal *v = ps.val.data() + (size_t)e * W, fs[3];
      for (PetscInt d = 0; d < D; d++) fs[d] = (v[d] + hdt * v[D + d]) + hdt * c->rnew[(size_t)e * D + d];
      if (D == 2) (void)TurnAndCap<2>(fs, &c->nrm[(size_t)e * D], c->cap[e], v);
      else (void)TurnAndCap<3>(fs, &c->nrm[(size_t)e * D], c->cap[e], v);
      for (PetscInt d = 0; d < D; d++) v[D + d] = c->rnew[(size_t)e * D + d];
    }
  }
  PetscCall(RiftPairStoreUpdate(rift, c->ps, c->act.data(), c->fresh));
  for (PetscInt i = 0; i < nl && bad < 0; i++)
    if (ps.start[i + 1] - ps.start[i] > c->nslot) bad = i;
  c->act.clear(); /* used once */
  c->fresh.clear();
  c->hdt = -1;
  PetscCall(RiftGetStepNumber(rift, &step));
  char msg[256];
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "has more than %" PetscInt_FMT " contacts (particles overlap badly: lower -rift_cfl or -rift_contact_cdt, or raise -rift_contact_slots)", c->nslot));
  const PetscReal *x;
  PetscCall(VecGetArrayRead(rift->X, &x));
  PetscCall(RiftParticleError(rift, bad, bad >= 0 ? x + (size_t)bad * rift->bs + rift->xoff : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, step));
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscFunctionReturn(0);
}

/* contact limit cdt sqrt(m_min/(max(k_n, k_s) A)) (docs/physics.md §6); masses never change */
static PetscErrorCode StableDt_Contact(RiftPhysics p, PetscReal *dt)
{
  Contact *c    = (Contact *)p->data;
  Rift     rift = p->rift;

  PetscFunctionBegin;
  if (!(c->mmin > 0)) {
    PetscReal l = PETSC_MAX_REAL;
    for (PetscInt i = 0; i < rift->nlocal; i++)
      if (rift->st->phase[i] == RIFT_PHASE_ROCK) l = PetscMin(l, rift->st->mass[i]);
    c->mmin = l;
  }
  *dt = c->mmin < PETSC_MAX_REAL ? c->cdt * std::sqrt(c->mmin / (PetscMax(c->kn, c->ks) * c->A)) : PETSC_MAX_REAL;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftContactGetEnergy_Private(Rift rift, PetscReal *e)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysics(rift, RIFTPHYSICSCONTACT, &p));
  PetscCallMPI(MPI_Allreduce(&((Contact *)p->data)->energy, e, 1, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Contact(RiftPhysics p, PetscViewer viewer)
{
  Contact *c = (Contact *)p->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "contact: k_n %g Pa/m, k_s %g Pa/m, friction %g deg (mu %g), damping ratio %g, distance %g, at most %" PetscInt_FMT " contacts per particle, springs in a sparse pair store (%" PetscInt_FMT " entries on rank 0), dt <= %g sqrt(m/(k_n A))\n", (double)c->kn, (double)c->ks, (double)c->friction, (double)c->mu, (double)c->zeta, (double)c->rcon, c->nslot, p->rift->st->pairs[c->ps].Size(), (double)c->cdt));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Contact(RiftPhysics p)
{
  PetscFunctionBegin;
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftContactSetParameters_C", NULL));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftContactSetSlots_C", NULL));
  delete (Contact *)p->data;
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSCONTACT
 * @brief RIFTPHYSICSCONTACT - "contact": contact between broken rock particles, and between different bodies
 * (docs/physics.md §3).
 *
 * A normal penalty F_n = k_n U_n A n with damping, and an incremental tangential spring capped by Coulomb friction,
 * dF_s/dt = -k_s A v_t, |F_s| <= mu |F_n|, between rock particles that are not kernel-bonded and closer than the
 * contact distance.  The springs are history on the pair: they live in the sparse pair store "contact"
 * (RiftGetPairStore()), so they migrate, reorder and restart with the particles.  Its stable step is cdt sqrt(m/(k_n A)).
 *
 * @par Options Database Keys
 * - `-rift_contact_kn <the scene's, else 2e8>` - normal stiffness k_n (Pa/m; RiftContactSetParameters())
 * - `-rift_contact_ks <0>` - tangential stiffness k_s (Pa/m; 0: k_n)
 * - `-rift_contact_friction <the scene's, else 35>` - friction angle (degrees), mu = tan
 * - `-rift_contact_damping <0.05>` - normal damping ratio zeta, in [0, 1]
 * - `-rift_contact_distance <1>` - contact distance 2R in units of dp, in (0, 2]
 * - `-rift_contact_slots <the scene's, else 12>` - most contacts of one particle (RiftContactSetSlots())
 * - `-rift_contact_cdt <0.2>` - contact time-step number, in (0, 1]
 *
 * @par Level
 * intermediate
 *
 * @see RiftContactSetParameters(), RiftContactSetSlots(), RiftSetBody(), RiftRockComputeEnergy()
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Contact(RiftPhysics p)
{
  Contact *c = new Contact();

  PetscFunctionBegin;
  c->kn                  = 0.2e9;
  c->ks                  = 0;
  c->friction            = 35.0;
  c->zeta                = 0.05;
  c->rfac                = 1.0;
  c->nslot               = 12;
  c->cdt                 = 0.2;
  c->hdt                 = -1;
  c->cand_builds         = -1;
  c->cand_broken         = -1;
  p->data                = c;
  for (RiftPhysicsType before : {RIFTPHYSICSGRAVITY, RIFTPHYSICSWATER, RIFTPHYSICSWALL}) PetscCall(RiftPhysicsSetRunAfter(p, before)); /* its forces add to theirs */
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftContactSetParameters_C", RiftContactSetParameters_Contact));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftContactSetSlots_C", RiftContactSetSlots_Contact));
  p->ops->setfromoptions = SetFromOptions_Contact;
  p->ops->setup          = SetUp_Contact;
  p->ops->rhs            = RHS_Contact;
  p->ops->poststep       = PostStep_Contact;
  p->ops->stabledt       = StableDt_Contact;
  p->ops->view           = View_Contact;
  p->ops->destroy        = Destroy_Contact;
  PetscFunctionReturn(0);
}
