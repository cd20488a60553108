/* Mirror clamps of the rock (docs/bending.md, "The mirror clamp").  A clamp is fixed rock, a motion group g > 0
   bonded to the free rock; its particles sit at u = 0 and take their stress from their neighbours, so the plate
   turns at the clamp face (the root rotation).  With -rift_rock_clamp_mirror a clamp particle within two supports of
   a face the scene declared (RiftRockAddClampFace()) enters the pair loop with the reversed velocity of the free
   particle at its mirror image across the face: the odd extension of the free rock's field, u = 0 on the face, as
   bending_operator.py's "mirror" clamp.  The face passes through the clamp's column next to the free rock (held at
   its prescribed velocity): a face between the two lattices would free the alternating zero-energy mode of the SPH
   gradient, whose odd extension about a point between two columns alternates as well (docs/bending.md).  Positions
   and the clamp's own velocity stay as prescribed; the pair loop's velocity gradients, density rate and viscosity
   (and through them the group's reaction and the step's signal speed) see the mirrored velocity.  The partners are
   found once, from the initial lattice, and kept in the field "mirror" (checkpointed); at every right-hand side the
   partners' velocities are gathered on every rank (a few dozen per face), so a partner beyond the ghost layer is no
   matter and the copied values are the same on any number of ranks. */
#include "rockimpl.h"
#include <algorithm>
#include <cmath>

static PetscErrorCode RiftRockAddClampFace_Rock(RiftPhysics p, PetscInt group, PetscInt axis, PetscReal x0)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  r->faces.push_back({group, axis, x0});
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockAddClampFace - declares a face of a clamp: the plane x[axis] = x0 where the fixed rock of motion
 * group g meets the free rock of its body.
 *
 * The declaration costs nothing by itself.  With `-rift_rock_clamp_mirror` each particle of group g within two
 * kernel supports of its nearest face of that group enters the rock's pair loop with the reversed velocity of the
 * free particle at its mirror image (an odd extension of the free rock's field, zero on the face), so the free rock
 * meets a clamp that does not let it turn at the face (docs/bending.md, "The mirror clamp").  The face must pass
 * through the clamp's column (row, layer) of particles next to the free rock, which is held at its prescribed
 * velocity: a face between the two lattices would free the alternating zero-energy mode of the SPH gradient, and
 * RiftSetUp() stops with an error if no face holds a clamp particle.  The clamped span then ends on that column,
 * dp/2 beyond where the lattices meet.  Call it in the scene, once per face.
 *
 * @par Logically collective
 * every rank declares the same faces.
 *
 * @param[in] rift  the Rift, in the scene (with the rock module)
 * @param[in] group the clamp's motion group, in [1, 8)
 * @param[in] axis  the face's normal direction, in [0, dim)
 * @param[in] x0    the face's position along it (m)
 *
 * @par Options Database Keys
 * - `-rift_rock_clamp_mirror <false>` - the mirror clamp on the declared faces
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetClampMirror(), RiftSetBody(), RiftRockGetReaction(), RIFTSCENEPLATE, RIFTSCENEWATERPLATE, RIFTSCENEGATE
 */
PetscErrorCode RiftRockAddClampFace(Rift rift, PetscInt group, PetscInt axis, PetscReal x0)
{
  RiftPhysics p;
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, comm, PETSC_ERR_ORDER, "Declare clamp faces before RiftSetUp() completes (in the scene)");
  PetscCheck(group > 0 && group < RIFT_MAX_GROUPS, comm, PETSC_ERR_ARG_OUTOFRANGE, "A clamp is a motion group in [1, %d), not %" PetscInt_FMT, RIFT_MAX_GROUPS, group);
  PetscCheck(axis >= 0 && axis < rift->dim, comm, PETSC_ERR_ARG_OUTOFRANGE, "The clamp face's normal direction %" PetscInt_FMT " must lie in [0, %" PetscInt_FMT ")", axis, rift->dim);
  PetscCheck(std::isfinite(x0), comm, PETSC_ERR_ARG_OUTOFRANGE, "The clamp face's position must be finite");
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockAddClampFace", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockAddClampFace_C", (RiftPhysics, PetscInt, PetscInt, PetscReal), (p, group, axis, x0));
  PetscFunctionReturn(0);
}

PetscErrorCode RockMirrorCompose_Private(RiftPhysics p)
{
  PetscFunctionBegin;
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockAddClampFace_C", RiftRockAddClampFace_Rock));
  PetscFunctionReturn(0);
}

/* the field of the partners, only when the mirror clamp is on */
PetscErrorCode RockMirrorSetUp_Private(Rift rift, Rock *r)
{
  PetscFunctionBegin;
  r->fid_mirror = -1, r->m_builds = -1;
  r->fcount.clear(), r->mneed.clear();
  if (!r->mirror) PetscFunctionReturn(0);
  PetscCheck(!r->faces.empty(), PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "-rift_rock_clamp_mirror needs clamp faces, and scene '%s' declares none (RiftRockAddClampFace()): its rock has no clamp, or the scene does not support the mirror clamp", rift->scenetype);
  PetscCall(RiftFieldRegister(rift, "mirror", 1, RIFT_FIELD_KEPT | RIFT_FIELD_GHOSTED, &r->fid_mirror)); /* partner's gid; -2 source; -1 neither */
  PetscFunctionReturn(0);
}

/* the nearest declared face of group g to x, and the distance; -1 if the group has none */
static PetscInt NearestFace(const Rock *r, PetscInt g, const PetscReal *x, PetscReal *dist)
{
  PetscInt f = -1;
  *dist      = PETSC_MAX_REAL;
  for (size_t k = 0; k < r->faces.size(); k++) {
    const RiftRockClampFace &c = r->faces[k];
    if (c.group != g) continue;
    const PetscReal d = PetscAbsReal(x[c.axis] - c.x0);
    if (d < *dist) *dist = d, f = (PetscInt)k;
  }
  return f;
}

/* From the staged particles (RiftSetUp, before a checkpoint replaces the field): each clamp particle within reach of
   its nearest face gets the global id of the free particle of its body at its mirror image, and those free particles
   become the sources (field -2), whose velocities every right-hand side gathers.  Positions are the lattice's, so the
   match is to a thousandth of dp.  Each face must hold a column of clamp particles and find images, and its clamp
   must be at rest (the odd extension -v is that of a fixed clamp). */
PetscErrorCode RockMirrorInitialize_Private(Rift rift, Rock *r)
{
  MPI_Comm        comm = PetscObjectComm((PetscObject)rift);
  const PetscInt  D = rift->dim, nl = rift->nlocal, W = D + 2, nf = (PetscInt)r->faces.size(); /* candidate record: gid, body, x */
  const PetscReal reach = 2 * r->vis_rc + 0.5 * rift->dp, tol = 1e-3 * rift->dp;

  PetscFunctionBegin;
  if (r->fid_mirror < 0) PetscFunctionReturn(0);
  PetscReal             *mir = RiftFieldArray(rift, r->fid_mirror);
  std::vector<PetscReal> mine, all;
  for (PetscInt i = 0; i < nl; i++) { /* the candidates: free rock within reach of a face (once, at set-up) */
    mir[i] = -1;
    const RiftStagedParticle *s = &rift->st->staged[i];
    if (s->phase != RIFT_PHASE_ROCK || s->group != 0) continue;
    bool near = false;
    for (const RiftRockClampFace &c : r->faces) near = near || PetscAbsReal(s->x[c.axis] - c.x0) < reach;
    if (!near) continue;
    mine.push_back((PetscReal)s->gid), mine.push_back((PetscReal)s->body);
    for (PetscInt d = 0; d < D; d++) mine.push_back(s->x[d]);
  }
  PetscCall(RiftAllGatherReals_Private(comm, mine, all));
  const size_t        ns = all.size() / W;
  std::vector<size_t> byx(ns);
  for (size_t k = 0; k < ns; k++) byx[k] = k;
  std::sort(byx.begin(), byx.end(), [&](size_t a, size_t b) { return all[a * W + 2] < all[b * W + 2] || (all[a * W + 2] == all[b * W + 2] && all[a * W] < all[b * W]); });
  std::vector<PetscInt64> cnt(4 * nf, 0), gcnt(4 * nf); /* per face: mirrored, without an image, held, moving */
  std::vector<PetscReal>  need;                         /* the partners of this rank's clamp particles */
  for (PetscInt i = 0; i < nl; i++) {
    const RiftStagedParticle *s = &rift->st->staged[i];
    if (s->phase != RIFT_PHASE_ROCK || s->group == 0) continue;
    PetscReal      dist;
    const PetscInt f = NearestFace(r, s->group, s->x, &dist);
    if (f < 0 || !(dist < reach)) continue;
    for (PetscInt d = 0; d < D; d++)
      if (s->v[d] != 0) cnt[4 * f + 3]++;
    if (dist <= tol) { /* the held column, its own image: keeps its prescribed velocity */
      cnt[4 * f + 2]++;
      continue;
    }
    PetscReal im[3] = {0, 0, 0};
    for (PetscInt d = 0; d < D; d++) im[d] = s->x[d];
    im[r->faces[f].axis] = 2 * r->faces[f].x0 - s->x[r->faces[f].axis];
    auto lo = std::lower_bound(byx.begin(), byx.end(), im[0] - tol, [&](size_t a, PetscReal v) { return all[a * W + 2] < v; });
    PetscInt64 gid = -1;
    for (auto it = lo; it != byx.end() && all[*it * W + 2] <= im[0] + tol && gid < 0; ++it) {
      const PetscReal *q  = all.data() + *it * W;
      bool             ok = q[1] == (PetscReal)s->body;
      for (PetscInt d = 1; d < D; d++) ok = ok && PetscAbsReal(q[2 + d] - im[d]) <= tol;
      if (ok) gid = (PetscInt64)q[0];
    }
    if (gid >= 0) mir[i] = (PetscReal)gid, need.push_back((PetscReal)gid), cnt[4 * f]++;
    else cnt[4 * f + 1]++;
  }
  PetscCallMPI(MPI_Allreduce(cnt.data(), gcnt.data(), (PetscMPIInt)(4 * nf), MPIU_INT64, MPI_SUM, comm));
  r->fcount = gcnt;
  for (PetscInt f = 0; f < nf; f++) {
    const RiftRockClampFace &c = r->faces[f];
    PetscCheck(gcnt[4 * f + 3] == 0, comm, PETSC_ERR_ARG_WRONG, "-rift_rock_clamp_mirror: clamp face %" PetscInt_FMT " (group %" PetscInt_FMT ") moves: the mirror clamp (the reversed velocity of the image) is that of a fixed clamp", f, c.group);
    PetscCheck(gcnt[4 * f + 2] > 0, comm, PETSC_ERR_ARG_WRONG, "-rift_rock_clamp_mirror: clamp face %" PetscInt_FMT " (group %" PetscInt_FMT ", x[%" PetscInt_FMT "] = %g) passes through no column of clamp particles: put it on the clamp's column next to the free rock (a face between the two lattices frees the alternating zero-energy mode of the SPH gradient, docs/bending.md); for a scene's clamp, make its length a whole number of particle spacings", f, c.group, c.axis, (double)c.x0);
    PetscCheck(gcnt[4 * f] > 0, comm, PETSC_ERR_ARG_WRONG, "-rift_rock_clamp_mirror: no clamp particle near face %" PetscInt_FMT " (group %" PetscInt_FMT ", x[%" PetscInt_FMT "] = %g) has a free particle of its body at its mirror image (%" PetscInt64_FMT " without one): the free rock's lattice must continue the clamp's across the face", f, c.group, c.axis, (double)c.x0, gcnt[4 * f + 1]);
  }
  /* the sources: the partners, listed on every rank (sorted, each once) and marked on their owners */
  PetscCall(RiftAllGatherReals_Private(comm, need, r->mneed));
  std::sort(r->mneed.begin(), r->mneed.end());
  r->mneed.erase(std::unique(r->mneed.begin(), r->mneed.end()), r->mneed.end());
  for (PetscInt i = 0; i < nl; i++)
    if (mir[i] == -1 && std::binary_search(r->mneed.begin(), r->mneed.end(), (PetscReal)rift->st->staged[i].gid)) mir[i] = -2;
  PetscFunctionReturn(0);
}

/* before the pair loop: every clamp particle with a partner (owned or ghost, packed order) takes the reversed
   velocity of its partner in the hot array; RockMirrorRestore_Private puts the prescribed one back.  Which packed
   particles those are, and which of the sorted sources each takes, changes only with the lists (cached per build).
   Every rank gathers the same sources, so the check that none is gone is the same on all */
PetscErrorCode RockMirrorApply_Private(Rift rift, Rock *r)
{
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  const PetscInt   D = rift->dim, nl = rift->nlocal, HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), bs = rift->bs, vo = rift->voff, W = D + 1;
  PetscReal       *hot = rift->st->hot.data();
  const PetscReal *Y   = rift->Y;

  PetscFunctionBegin;
  r->msave_v.clear();
  if (r->fid_mirror < 0) PetscFunctionReturn(0);
  const PetscReal *mir = RiftFieldArray(rift, r->fid_mirror);
  if (r->m_builds != rift->st->nb.nbuilds) { /* the mirrored packed particles and their partners' rank in mneed */
    const PetscInt  nall = nl + rift->nghost, *perm = rift->st->perm.data(), *hph = rift->st->hph.data();
    r->mk.clear(), r->mj.clear(), r->nmirror_ghost = 0;
    for (PetscInt k = 0; k < nall; k++) {
      if (hph[k] != RIFT_PHASE_ROCK || mir[perm[k]] < 0) continue;
      const auto it = std::lower_bound(r->mneed.begin(), r->mneed.end(), mir[perm[k]]);
      PetscCheck(it != r->mneed.end() && *it == mir[perm[k]], PETSC_COMM_SELF, PETSC_ERR_PLIB, "The mirror partner %" PetscInt64_FMT " of a clamp particle is not among the sources", (PetscInt64)mir[perm[k]]); /* by construction */
      r->mk.push_back(k), r->mj.push_back((PetscInt)(it - r->mneed.begin()));
      r->nmirror_ghost += perm[k] >= nl;
    }
    r->m_builds = rift->st->nb.nbuilds;
  }
  std::vector<PetscReal> mine;
  for (PetscInt i = 0; i < nl; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK || mir[i] != -2) continue;
    mine.push_back((PetscReal)rift->st->gid[i]);
    for (PetscInt d = 0; d < D; d++) mine.push_back(Y[(size_t)i * bs + vo + d]);
  }
  PetscCall(RiftAllGatherReals_Private(comm, mine, r->msrc));
  const size_t        ns = r->msrc.size() / W;
  std::vector<size_t> byid(ns);
  for (size_t k = 0; k < ns; k++) byid[k] = k;
  const PetscReal *src = r->msrc.data();
  std::sort(byid.begin(), byid.end(), [&](size_t a, size_t b) { return src[a * W] < src[b * W]; });
  bool same = ns == r->mneed.size();
  for (size_t k = 0; k < ns && same; k++) same = src[byid[k] * W] == r->mneed[k];
  PetscCheck(same, comm, PETSC_ERR_ARG_WRONGSTATE, "-rift_rock_clamp_mirror: %zu of the %zu free particles that mirror a clamp are left (one left the domain, through an open face?): the mirror clamp needs them all", ns, r->mneed.size());
  r->msave_v.resize(r->mk.size() * D);
  for (size_t j = 0; j < r->mk.size(); j++) { /* byid[mj] is the partner's record, as the sorted gids equal mneed */
    const PetscReal *v = src + byid[r->mj[j]] * W + 1;
    for (PetscInt d = 0; d < D; d++) {
      r->msave_v[j * D + d] = hot[(size_t)r->mk[j] * HS + HV + d];
      hot[(size_t)r->mk[j] * HS + HV + d] = -v[d];
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode RockMirrorRestore_Private(Rift rift, Rock *r)
{
  const PetscInt D = rift->dim, HS = RIFT_HOT(D), HV = RIFT_HOT_V(D);
  PetscReal     *hot = rift->st->hot.data();

  PetscFunctionBegin;
  for (size_t j = 0; j < r->msave_v.size() / D; j++)
    for (PetscInt d = 0; d < D; d++) hot[(size_t)r->mk[j] * HS + HV + d] = r->msave_v[j * D + d];
  r->msave_v.clear();
  PetscFunctionReturn(0);
}

PetscErrorCode RockMirrorView_Private(Rift rift, Rock *r, PetscViewer viewer)
{
  PetscFunctionBegin;
  if (r->fid_mirror < 0) PetscFunctionReturn(0);
  PetscInt64 lg = r->nmirror_ghost, gg, n[3] = {0, 0, 0}; /* mirrored, without an image, held: the faces' sums */
  PetscCallMPI(MPI_Allreduce(&lg, &gg, 1, MPIU_INT64, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  for (size_t f = 0; f < r->fcount.size() / 4; f++)
    for (PetscInt k = 0; k < 3; k++) n[k] += r->fcount[4 * f + k];
  PetscCall(PetscViewerASCIIPrintf(viewer, "rock mirror clamp: %" PetscInt_FMT " faces through %" PetscInt64_FMT " held clamp particles; %" PetscInt64_FMT " clamp particles within two supports take the reversed velocity of their image in the free rock (%zu sources; %" PetscInt64_FMT " ghost copies mirrored in the last lists), %" PetscInt64_FMT " have none\n", (PetscInt)r->faces.size(), n[2], n[0], r->mneed.size(), gg, n[1]));
  for (size_t f = 0; f < r->faces.size() && r->fcount.size() == 4 * r->faces.size(); f++)
    PetscCall(PetscViewerASCIIPrintf(viewer, "  face %zu: group %" PetscInt_FMT ", x[%" PetscInt_FMT "] = %g: %" PetscInt64_FMT " held, %" PetscInt64_FMT " mirrored, %" PetscInt64_FMT " without an image\n", f, r->faces[f].group, r->faces[f].axis, (double)r->faces[f].x0, r->fcount[4 * f + 2], r->fcount[4 * f], r->fcount[4 * f + 1]));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetClampMirror - whether the mirror clamp acts (`-rift_rock_clamp_mirror` with faces declared by the
 * scene, RiftRockAddClampFace()).
 *
 * With it a clamped span ends on the clamp's held column, dp/2 beyond where the lattices meet: a program that compares
 * with beam theory lengthens the span accordingly.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, set up
 * @param[out] on   PETSC_TRUE if the mirror clamp acts
 *
 * @par Options Database Keys
 * - `-rift_rock_clamp_mirror <false>` - the mirror clamp
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockAddClampFace()
 */
PetscErrorCode RiftRockGetClampMirror(Rift rift, PetscBool *on)
{
  Rock *r;

  PetscFunctionBegin;
  PetscValidBoolPointer(on, 2);
  PetscCheck(rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Call RiftRockGetClampMirror() after RiftSetUp()");
  PetscCall(RiftRockGetData_Private(rift, &r));
  *on = (PetscBool)(r->fid_mirror >= 0);
  PetscFunctionReturn(0);
}
