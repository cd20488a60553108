/* Contact between broken rock particles (DP), and between different bodies (PHYSICS.md §3):
   normal penalty F_n = k_n U_n A n with optional damping -eta_n (v_ab.n) n,
   eta_n = 2 zeta sqrt(m_eff k_n A), and an incremental tangential spring capped by Coulomb,
     dF_s/dt = -k_s A v_t,   |F_s| <= mu |F_n|.
   A pair is in contact when it is not kernel-bonded (bonds: both intact, same body, not across a
   pre-cut of RiftRockAddCut) and closer
   than r_c = 2 R (R the contact radius, default dp/2).

   The tangential spring is history on the pair.  Each particle keeps it in "contact" slots of its
   state, [partner global id, F_s (dim)], so it migrates, reorders and restarts with the particle;
   the rates integrate it with the TS.  Pairs are gathers from both sides: partner b's slot holds
   exactly -F_s (negation is exact), so the forces stay equal and opposite without communication.
   After each step the slots of pairs that separated are freed, new contacts take a free slot, and
   every spring is turned into the current tangent plane (its magnitude kept) and capped (sliding). */
#include "../rock/rockimpl.h"
#include <cmath>

typedef struct {
  PetscReal kn, ks, friction, mu, zeta, rfac, cdt;
  PetscInt  nslot, off; /* slots per particle; state offset */
  Rock     *rock;
  PetscReal A, rcon;    /* contact length (area in 3D) and distance */
  /* scratch of the last rhs, by local index: slot active, its cap mu |F_n| and normal */
  std::vector<char>      act;
  std::vector<PetscReal> cap, nrm;
  std::vector<std::pair<PetscInt, PetscInt64>> fresh; /* (local index, partner gid) without a slot */
  PetscReal energy;                                   /* local, last rhs */
  PetscReal mmin;
} Contact;

PetscErrorCode RiftContactSetParameters(Rift rift, PetscReal kn, PetscReal fric)
{
  PetscFunctionBegin;
  PetscCheck(kn > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Contact stiffness k_n %g must be positive (Pa/m)", (double)kn);
  PetscCheck(fric >= 0 && fric < 90, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Contact friction angle %g must lie in [0, 90) degrees", (double)fric);
  rift->contact_kn       = kn;
  rift->contact_friction = fric;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftContactSetSlots(Rift rift, PetscInt nslot)
{
  PetscFunctionBegin;
  PetscCheck(nslot >= 1 && nslot <= 64, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Contact slots %" PetscInt_FMT " must lie in [1, 64]", nslot);
  rift->contact_slots = nslot;
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_Contact(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Contact *c    = (Contact *)p->data;
  Rift     rift = p->rift;
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  if (rift->contact_kn > 0) c->kn = rift->contact_kn, c->friction = rift->contact_friction;
  if (rift->contact_slots > 0) c->nslot = rift->contact_slots;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift contact options");
  PetscCall(PetscOptionsReal("-rift_contact_kn", "Normal stiffness k_n (Pa/m; force = k_n overlap dp)", "RiftContactSetParameters", c->kn, &c->kn, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_ks", "Tangential stiffness k_s (Pa/m; 0: k_n)", "", c->ks, &c->ks, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_friction", "Contact friction angle (degrees): mu = tan", "RiftContactSetParameters", c->friction, &c->friction, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_damping", "Normal damping ratio zeta", "", c->zeta, &c->zeta, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_distance", "Contact distance 2R in units of dp", "", c->rfac, &c->rfac, NULL));
  PetscCall(PetscOptionsInt("-rift_contact_slots", "Tangential-history slots per particle (most contacts one particle can have)", "", c->nslot, &c->nslot, NULL));
  PetscCall(PetscOptionsReal("-rift_contact_cdt", "Contact time-step number: dt <= cdt sqrt(m/(k_n A))", "", c->cdt, &c->cdt, NULL));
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
  PetscCall(RiftStateAddComponent(rift, "contact", c->nslot * (1 + rift->dim), &c->off));
  c->A    = rift->dim == 2 ? rift->dp : rift->dp * rift->dp;
  c->rcon = c->rfac * rift->dp;
  PetscCheck(c->rcon <= rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK], PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Contact distance %g exceeds the rock's kernel support %g: the neighbour lists would miss contacts; lower -rift_contact_distance or raise -rift_h_over_dp (-rift_h_over_dp_rock)", (double)c->rcon, (double)(rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK]));
  PetscFunctionReturn(0);
}

static PetscErrorCode Initialize_Contact(RiftPhysics p)
{
  Contact   *c    = (Contact *)p->data;
  Rift       rift = p->rift;
  PetscReal *x;
  const PetscInt W = 1 + rift->dim;

  PetscFunctionBegin;
  PetscCall(VecGetArray(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++)
    for (PetscInt s = 0; s < c->nslot; s++) {
      PetscReal *sl = x + (size_t)i * rift->bs + c->off + s * W;
      sl[0]         = -1;
      for (PetscInt d = 0; d < rift->dim; d++) sl[1 + d] = 0;
    }
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscFunctionReturn(0);
}

/* The spring fs turned into the tangent plane of n, keeping its length (PHYSICS.md §3), then capped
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

template <int D, class K>
static PetscErrorCode RHS_Contact_Loop(Rift rift, Contact *c)
{
  const PetscInt    bs = rift->bs, vo = rift->voff, nl = rift->nlocal, nall = nl + rift->nghost, NP = RIFT_NUM_PHASES, S = c->nslot, W = 1 + D;
  const PetscInt    HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HM = RIFT_HOT_M(D);
  const PetscReal  *hot = rift->st->hot.data(), *Y = rift->Y;
  const PetscInt   *perm = rift->st->perm.data(), *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *hph = rift->st->hph.data();
  const PetscInt   *bkey = c->rock->bkey.data(), *grp = c->rock->grp.data(), ncut = c->rock->ncut;
  const PetscReal  *cuts = rift->st->cuts.data();
  const PetscInt64 *gid  = rift->st->gid.data();
  PetscReal        *F    = rift->F;
  const PetscReal   rc2 = c->rcon * c->rcon, knA = c->kn * c->A, ksA = c->ks * c->A, mu = c->mu;
  PetscReal         energy = 0;

  PetscFunctionBegin;
  c->act.assign((size_t)nl * S, 0);
  c->cap.resize((size_t)nl * S);
  c->nrm.resize((size_t)nl * S * D);
  c->fresh.clear();
  for (PetscInt a = 0; a < nall; a++) {
    const PetscInt i = perm[a];
    if (hph[a] != RIFT_PHASE_ROCK || i >= nl) continue;
    const PetscReal *ya = hot + a * HS, ma = ya[HM], *slots = Y + (size_t)i * bs + c->off;
    PetscReal        force[D];
    for (PetscInt d = 0; d < D; d++) force[d] = 0;
    for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
      const PetscInt b = nbr[k];
      const bool same = bkey[a] >= 0 && bkey[a] == bkey[b];
      if (same && !ncut) continue;   /* kernel-bonded */
      if (grp[a] && grp[b]) continue;                    /* two prescribed particles */
      const PetscReal *yb = hot + b * HS;
      PetscReal        dx[D], dv[D], r2 = 0;
      for (PetscInt d = 0; d < D; d++) dx[d] = ya[d] - yb[d], dv[d] = ya[HV + d] - yb[HV + d], r2 += dx[d] * dx[d];
      if (r2 >= rc2 || r2 <= 0) continue;
      if (same && !RiftRockCutBetween(cuts, ncut, ya, yb)) continue; /* kernel-bonded: not across a pre-cut */
      const PetscReal r = std::sqrt(r2), Un = c->rcon - r;
      PetscReal       n[D], vn = 0;
      for (PetscInt d = 0; d < D; d++) n[d] = dx[d] / r, vn += dv[d] * n[d];
      const PetscReal mb = yb[HM], meff = ma * mb / (ma + mb);
      const PetscReal fn = PetscMax(knA * Un - 2.0 * c->zeta * std::sqrt(meff * knA) * vn, 0.0);
      /* tangential spring of this pair */
      const PetscReal g  = (PetscReal)gid[perm[b]];
      PetscInt        s  = -1;
      for (PetscInt q = 0; q < S; q++)
        if (slots[q * W] == g) {
          s = q;
          break;
        }
      PetscReal ft[D], ft2 = 0;
      for (PetscInt d = 0; d < D; d++) ft[d] = 0;
      if (s >= 0) {
        const PetscReal fmax = mu * fn;
        ft2                  = TurnAndCap<D>(slots + s * W + 1, n, fmax, ft);
        PetscReal *rate = F + (size_t)i * bs + c->off + s * W + 1;
        for (PetscInt d = 0; d < D; d++) rate[d] = -ksA * (dv[d] - vn * n[d]);
        c->act[(size_t)i * S + s] = 1;
        c->cap[(size_t)i * S + s] = fmax;
        for (PetscInt d = 0; d < D; d++) c->nrm[((size_t)i * S + s) * D + d] = n[d];
      } else c->fresh.push_back({i, gid[perm[b]]});
      for (PetscInt d = 0; d < D; d++) force[d] += fn * n[d] + ft[d];
      energy += 0.25 * knA * Un * Un + 0.25 * ft2 / ksA; /* each pair is visited from both sides */
    }
    PetscReal *fa = F + (size_t)i * bs + vo;
    for (PetscInt d = 0; d < D; d++) fa[d] += force[d] / ma;
  }
  c->energy = energy;
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Contact(RiftPhysics p)
{
  PetscFunctionBegin;
  RIFT_DISPATCH(p->rift, RHS_Contact_Loop, p->rift, (Contact *)p->data);
  PetscFunctionReturn(0);
}

/* after the step: free the slots of separated pairs, turn the springs into the current tangent
   plane and cap them (Coulomb sliding), give new contacts a slot */
static PetscErrorCode PostStep_Contact(RiftPhysics p)
{
  Contact       *c    = (Contact *)p->data;
  Rift           rift = p->rift;
  const PetscInt D = rift->dim, S = c->nslot, W = 1 + D, nl = rift->nlocal;
  PetscReal     *x;
  PetscInt       bad = -1, step;

  PetscFunctionBegin;
  const PetscBool fresh = (PetscBool)((PetscInt)c->act.size() == nl * S); /* a rhs since the last migration */
  PetscCall(VecGetArray(rift->X, &x));
  for (PetscInt i = 0; i < nl && fresh; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK) continue;
    PetscReal *slots = x + (size_t)i * rift->bs + c->off;
    for (PetscInt s = 0; s < S; s++) {
      PetscReal *sl = slots + s * W;
      if (sl[0] < 0) continue;
      if (!c->act[(size_t)i * S + s]) {
        sl[0] = -1;
        for (PetscInt d = 0; d < D; d++) sl[1 + d] = 0;
        continue;
      }
      if (D == 2) (void)TurnAndCap<2>(sl + 1, &c->nrm[((size_t)i * S + s) * D], c->cap[(size_t)i * S + s], sl + 1);
      else (void)TurnAndCap<3>(sl + 1, &c->nrm[((size_t)i * S + s) * D], c->cap[(size_t)i * S + s], sl + 1);
    }
  }
  if (!fresh) c->fresh.clear();
  for (const auto &fr : c->fresh) {
    PetscReal *slots = x + (size_t)fr.first * rift->bs + c->off;
    PetscInt   s     = 0;
    while (s < S && slots[s * W] >= 0) s++;
    if (s == S) {
      if (bad < 0) bad = fr.first;
      continue;
    }
    slots[s * W] = (PetscReal)fr.second;
    for (PetscInt d = 0; d < D; d++) slots[s * W + 1 + d] = 0;
  }
  c->act.clear(); /* used once */
  PetscCall(RiftGetStepNumber(rift, &step));
  char msg[256];
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "has more than %" PetscInt_FMT " contacts (raise -rift_contact_slots)", S));
  PetscCall(RiftParticleError(rift, bad, bad >= 0 ? x + (size_t)bad * rift->bs + rift->xoff : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, step));
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscFunctionReturn(0);
}

/* contact limit cdt sqrt(m_min/(max(k_n, k_s) A)) (PHYSICS.md §6); masses never change */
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
  PetscCall(PetscViewerASCIIPrintf(viewer, "contact: k_n %g Pa/m, k_s %g Pa/m, friction %g deg (mu %g), damping ratio %g, distance %g, %" PetscInt_FMT " history slots per particle, dt <= %g sqrt(m/(k_n A))\n", (double)c->kn, (double)c->ks, (double)c->friction, (double)c->mu, (double)c->zeta, (double)c->rcon, c->nslot, (double)c->cdt));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Contact(RiftPhysics p)
{
  PetscFunctionBegin;
  delete (Contact *)p->data;
  PetscFunctionReturn(0);
}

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
  p->data                = c;
  p->priority            = 40;
  p->ops->setfromoptions = SetFromOptions_Contact;
  p->ops->setup          = SetUp_Contact;
  p->ops->initialize     = Initialize_Contact;
  p->ops->rhs            = RHS_Contact;
  p->ops->poststep       = PostStep_Contact;
  p->ops->stabledt       = StableDt_Contact;
  p->ops->view           = View_Contact;
  p->ops->destroy        = Destroy_Contact;
  PetscFunctionReturn(0);
}
