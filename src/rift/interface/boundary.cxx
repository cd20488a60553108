/* Open faces of the domain (docs/boundaries.md): declaring them (RiftSetFaceOpen, -rift_open_faces), the face a
   particle leaves by, the error for one that leaves through a closed face (which face, and why), the booking of what
   leaves through an open face, and what was removed (RiftGetRemoved). */
#include <rift/private/riftimpl.h>
#include <algorithm>
#include <cmath>
#include <string>

const char *const RiftFaces[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax", "RiftFace", "RIFT_FACE_", NULL};

/**
 * @brief RiftSetFaceOpen - declares a face of the domain open or closed.
 *
 * A particle that leaves the domain through an open face is removed at the next neighbour-list rebuild (the step
 * after it left), counted and its mass booked per phase (RiftGetRemoved(), -rift_view); the result is the same on
 * any number of ranks.  A particle that leaves through a closed face stops the run with an error that names the
 * face and says why: past the top of the walls that line it (not a leak), beside them (a leaking wall), or where no
 * wall is.  An open face removes whatever crosses it, so a scene that opens a face lined by walls puts the face at
 * the walls' outer surface: what leaves there went over them.  Water found inside the layers of a RiftAddWallLayers()
 * wall at a rebuild stops the run as a leak, so a leak does not pass for an outflow.  Faces are closed
 * unless a scene or the program opens them; a program's call before RiftSetUp() beats the scene's.  A face of a
 * periodic direction cannot be open.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift the Rift
 * @param[in] face the face (RIFT_FACE_XMIN, ..., RIFT_FACE_ZMAX; the z faces only in 3D)
 * @param[in] open PETSC_TRUE: particles may leave through it
 *
 * @par Options Database Keys
 * - `-rift_open_faces <list>` - the open faces, e.g. `xmax,ymax`, or `none` (replaces the scene's and the program's)
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetFaceOpen(), RiftGetRemoved(), RiftSetDomain(), RiftSetPeriodic()
 */
PetscErrorCode RiftSetFaceOpen(Rift rift, RiftFace face, PetscBool open)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Declare open faces before RiftSetUp() completes");
  PetscCheck(face >= 0 && face < RIFT_NUM_FACES, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Face %d is not a RiftFace (0 to %d: RIFT_FACE_XMIN to RIFT_FACE_ZMAX)", (int)face, RIFT_NUM_FACES - 1);
  if (RiftSettingFromScene_Private(rift, &rift->openset, (PetscInt)1 << face)) PetscFunctionReturn(0);
  rift->open[face] = open;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetFaceOpen - whether a face of the domain is open.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  face the face
 * @param[out] open whether particles may leave through it
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetFaceOpen()
 */
PetscErrorCode RiftGetFaceOpen(Rift rift, RiftFace face, PetscBool *open)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(face >= 0 && face < RIFT_NUM_FACES, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Face %d is not a RiftFace (0 to %d)", (int)face, RIFT_NUM_FACES - 1);
  *open = rift->open[face];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetRemoved - the particles of a phase removed through the open faces so far, and their mass.
 *
 * The count and mass are global and the same on every rank and any number of ranks; a restart carries them.  With
 * them, the mass in the domain plus the mass removed is the mass the scene made.
 *
 * @par Not collective
 *
 * @param[in]  rift  the Rift
 * @param[in]  phase the phase
 * @param[out] count particles removed (or NULL)
 * @param[out] mass  their mass, kg (per metre in 2D; or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetFaceOpen(), RiftGetGlobalSize()
 */
PetscErrorCode RiftGetRemoved(Rift rift, RiftPhase phase, PetscInt64 *count, PetscReal *mass)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(phase >= 0 && phase < RIFT_NUM_PHASES, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Phase %d is not a RiftPhase", (int)phase);
  if (count) *count = rift->nremoved[phase];
  if (mass) *mass = rift->mremoved[phase];
  PetscFunctionReturn(0);
}

/* "xmin,ymax" (or "none") */
static std::string OpenList(Rift rift, PetscInt plus)
{
  std::string s;
  for (PetscInt f = 0; f < 2 * rift->dim; f++)
    if (rift->open[f] || f == plus) s += (s.empty() ? "" : ",") + std::string(RiftFaces[f]);
  return s.empty() ? "none" : s;
}

/* After the scene: -rift_open_faces, then the checks (a face of the dimension, not periodic). */
PetscErrorCode RiftOpenFacesSetUp_Private(Rift rift)
{
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
  char      buf[256];
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(buf, OpenList(rift, -1).c_str(), sizeof(buf)));
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift open boundary options (docs/boundaries.md)", "RiftSetFaceOpen");
  PetscCall(PetscOptionsString("-rift_open_faces", "Faces of the domain through which particles leave (removed and counted): a list of xmin,xmax,ymin,ymax,zmin,zmax, or none", "RiftSetFaceOpen", buf, buf, sizeof(buf), &set));
  PetscOptionsEnd();
  if (set) {
    PetscBool open[RIFT_NUM_FACES] = {PETSC_FALSE};
    std::string s(buf);
    size_t      a = 0;
    while (a <= s.size()) {
      size_t            b = s.find(',', a);
      const std::string t = s.substr(a, b == std::string::npos ? std::string::npos : b - a);
      a                   = b == std::string::npos ? s.size() + 1 : b + 1;
      if (t.empty() || t == "none") continue;
      PetscInt f = -1;
      for (PetscInt k = 0; k < RIFT_NUM_FACES; k++)
        if (t == RiftFaces[k]) f = k;
      PetscCheck(f >= 0, comm, PETSC_ERR_ARG_WRONG, "-rift_open_faces: unknown face '%s'; give a comma-separated list of xmin, xmax, ymin, ymax, zmin, zmax, or none", t.c_str());
      PetscCheck(f < 2 * rift->dim, comm, PETSC_ERR_ARG_WRONG, "-rift_open_faces: face '%s' does not exist in a %" PetscInt_FMT "D scene", t.c_str(), rift->dim);
      open[f] = PETSC_TRUE;
    }
    for (PetscInt f = 0; f < RIFT_NUM_FACES; f++) rift->open[f] = open[f];
  }
  for (PetscInt f = 0; f < RIFT_NUM_FACES; f++) {
    if (!rift->open[f]) continue;
    PetscCheck(f < 2 * rift->dim, comm, PETSC_ERR_ARG_WRONG, "Face %s is declared open, but scene '%s' is %" PetscInt_FMT "D", RiftFaces[f], rift->scenetype, rift->dim);
    PetscCheck(!rift->periodic[f / 2], comm, PETSC_ERR_ARG_INCOMP, "Face %s is declared open, but direction %c is periodic (a particle that leaves through one face enters at the other): drop %s from -rift_open_faces (open faces now: %s)", RiftFaces[f], (char)('x' + f / 2), RiftFaces[f], OpenList(rift, -1).c_str());
  }
  PetscFunctionReturn(0);
}

/* The face through which x lies outside the domain, or -1: a closed one if x is beyond any (then it is an error,
   as the end-of-step pass decides), else the first open one (a removal). */
PetscErrorCode RiftFaceOf_Private(Rift rift, const PetscReal x[], PetscInt *face)
{
  PetscInt open = -1;

  PetscFunctionBegin;
  *face = -1;
  for (PetscInt d = 0; d < rift->dim && *face < 0; d++) {
    if (rift->periodic[d]) continue;
    const PetscInt f = x[d] < rift->lo[d] ? 2 * d : (x[d] > rift->hi[d] ? 2 * d + 1 : -1);
    if (f < 0) continue;
    if (!rift->open[f]) *face = f;
    else if (open < 0) open = f;
  }
  if (*face < 0) *face = open;
  PetscFunctionReturn(0);
}

/* Whether x lies across the slab s (RiftStore::slabs) from its wall box: along the box face it lines, from corner
   to corner where walls continue it, a support short of a free end (what passes over a wall's top edge dips below
   it by up to a support: its pressure holds it off the top particles). */
static PetscBool SlabAcross(Rift rift, const PetscReal *s, const PetscReal x[])
{
  const PetscInt d = (PetscInt)s[0] / 2, mask = (PetscInt)s[9];

  for (PetscInt e = 0; e < rift->dim; e++) {
    if (e == d) continue;
    const PetscReal lo = s[3 + e] - (((mask >> (2 * e)) & 1) ? s[2] : -rift->rc), hi = s[6 + e] + (((mask >> (2 * e + 1)) & 1) ? s[2] : -rift->rc);
    if (!(x[e] >= lo && x[e] <= hi)) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

/*
  RiftDomainError_Private - stops every rank with the message about the first (lowest gid) particle that left the
  domain through a closed face: which face, and why, from the wall slabs of RiftAddWallLayers that line it (beside
  them and below their top: a leak, or water fallen along their outside; past their end: over the top, not a leak;
  no slab: nothing lines the face).  bad: this rank's local index or -1; x: its position.  Collective.
*/
PetscErrorCode RiftDomainError_Private(Rift rift, PetscInt bad, const PetscReal x[], PetscInt step)
{
  MPI_Comm   comm = PetscObjectComm((PetscObject)rift);
  PetscInt64 g;
  PetscReal  pos[4];
  PetscInt   f;
  char       where[128], head[256];

  PetscFunctionBegin;
  PetscCall(RiftParticleLocate_Private(rift, bad, x, &g, pos));
  if (g == INT64_MAX) PetscFunctionReturn(0);
  PetscCall(RiftFaceOf_Private(rift, pos, &f));
  if (rift->dim == 3) PetscCall(PetscSNPrintf(where, sizeof(where), "(%g, %g, %g)", (double)pos[0], (double)pos[1], (double)pos[2]));
  else PetscCall(PetscSNPrintf(where, sizeof(where), "(%g, %g)", (double)pos[0], (double)pos[1]));
  PetscCheck(f >= 0, comm, PETSC_ERR_PLIB, "Particle %" PetscInt64_FMT " at %s is reported outside the domain but lies inside it (please report this)", g, where);
  const PetscInt  d     = f / 2;
  const PetscReal plane = f % 2 ? rift->hi[d] : rift->lo[d];
  PetscBool       lined = PETSC_FALSE, beside = PETSC_FALSE; /* the slabs are the same on every rank */
  for (size_t k = 0; k < rift->st->slabs.size(); k += RIFT_SLAB) {
    const PetscReal *s = &rift->st->slabs[k];
    if ((PetscInt)s[0] != f) continue;
    lined  = PETSC_TRUE;
    beside = (PetscBool)(beside || SlabAcross(rift, s, pos));
  }
  PetscCall(PetscSNPrintf(head, sizeof(head), "Particle %" PetscInt64_FMT " (%s) at %s left the domain at step %" PetscInt_FMT " through its closed face %s (%c = %g)", g, RiftPhases[(int)pos[3]], where, step, RiftFaces[f], (char)('x' + d), (double)plane));
  if (beside) SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "%s, beside the walls that line that face and below their top: a wall leaks (the step is too large for the flow, or the wall too thin: lower -rift_cfl or add wall layers), or the particle went over the top and fell along the wall's outside (then declare the face open: -rift_open_faces %s)", head, OpenList(rift, f).c_str());
  if (lined) SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "%s, past the end of the walls that line it (over their top, not a wall leak): declare the face open to remove what leaves there (-rift_open_faces %s) or enlarge the domain", head, OpenList(rift, f).c_str());
  SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "%s, where no wall lines it: declare the face open to remove what leaves there (-rift_open_faces %s), enlarge the domain, or lower the time step if the particle was thrown out", head, OpenList(rift, f).c_str());
}

/*
  RiftOutflowBook_Private - at a rebuild: marks the owned particles beyond an open face (gone[i] = 1), books them (count and mass per phase, summed in
  global-id order; their ids join the sorted list of removed ids on every rank), drops their pair entries and
  those of their partners, and lowers the global counts.  *nleave: how many, over all ranks.  The caller removes
  them (RiftRedistribute).  Collective.
*/
PetscErrorCode RiftOutflowBook_Private(Rift rift, std::vector<char> &gone, PetscInt64 *nleave)
{
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  RiftStore       *st   = rift->st;
  const PetscInt   nl = rift->nlocal, bs = rift->bs;
  const PetscReal *x;
  PetscInt64       n = 0;

  PetscFunctionBegin;
  *nleave = 0;
  if (!RiftAnyFaceOpen(rift)) PetscFunctionReturn(0);
  gone.assign(nl, 0);
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < nl; i++) {
    PetscInt f;
    PetscCall(RiftFaceOf_Private(rift, x + (size_t)i * bs + rift->xoff, &f));
    if (f >= 0 && rift->open[f]) gone[i] = 1, n++;
  }
  PetscCallMPI(MPI_Allreduce(&n, nleave, 1, MPIU_INT64, MPI_SUM, comm));
  if (!*nleave) {
    PetscCall(VecRestoreArrayRead(rift->X, &x));
    PetscFunctionReturn(0);
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  /* every rank books all of them in global-id order: the same sums on any number of ranks */
  std::vector<PetscReal> mine;
  for (PetscInt i = 0; i < nl; i++)
    if (gone[i]) mine.push_back((PetscReal)st->gid[i]), mine.push_back((PetscReal)st->phase[i]), mine.push_back(st->mass[i]); /* ids are exact in a double below 2^53 */
  std::vector<PetscReal> all;
  PetscCall(RiftAllGatherReals_Private(comm, mine, all));
  std::vector<std::pair<PetscInt64, PetscInt>> rows;
  for (PetscInt k = 0; k < (PetscInt)(all.size() / 3); k++) rows.push_back({(PetscInt64)all[3 * k], k});
  std::sort(rows.begin(), rows.end());
  std::vector<PetscInt64> gids;
  for (const auto &r : rows) {
    const PetscInt p = (PetscInt)all[3 * r.second + 1];
    rift->nremoved[p]++;
    rift->mremoved[p] += all[3 * r.second + 2];
    rift->nphase[p]--;
    gids.push_back(r.first);
  }
  std::vector<PetscInt64> merged;
  std::merge(st->removed.begin(), st->removed.end(), gids.begin(), gids.end(), std::back_inserter(merged));
  st->removed.swap(merged);
  rift->nglobal -= *nleave;
  PetscCall(RiftPairStoresDrop_Private(rift, gone, gids));
  PetscFunctionReturn(0);
}

/* "water 12 (3.6 kg), rock 1 (5 kg)" or "none": what left through the open faces (mass per metre in 2D) */
PetscErrorCode RiftRemovedSummary_Private(Rift rift, char line[], size_t len)
{
  char piece[128];

  PetscFunctionBegin;
  line[0] = 0;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
    if (rift->nremoved[p]) {
      PetscCall(PetscSNPrintf(piece, sizeof(piece), "%s%s %" PetscInt64_FMT " (%g kg%s)", line[0] ? ", " : "", RiftPhases[p], rift->nremoved[p], (double)rift->mremoved[p], rift->dim == 2 ? " per m" : ""));
      PetscCall(PetscStrlcat(line, piece, len));
    }
  if (!line[0]) PetscCall(PetscStrncpy(line, "none", len));
  PetscFunctionReturn(0);
}

/* -rift_view: the open faces and what left through them */
PetscErrorCode RiftOpenFacesView_Private(Rift rift, PetscViewer viewer)
{
  char line[512];

  PetscFunctionBegin;
  if (!RiftAnyFaceOpen(rift)) PetscFunctionReturn(0);
  PetscCall(RiftRemovedSummary_Private(rift, line, sizeof(line)));
  PetscCall(PetscViewerASCIIPrintf(viewer, "open faces: %s; removed through them: %s (in %" PetscInt_FMT " rebuilds)\n", OpenList(rift, -1).c_str(), line, rift->nremovals));
  PetscFunctionReturn(0);
}

/* the slab of wall layers water at x has leaked into (RiftWallLeakCheck_Private), or -1 */
static PetscInt SlabHolding(Rift rift, const PetscReal x[])
{
  const std::vector<PetscReal> &sl = rift->st->slabs;
  const PetscReal               half = 0.5 * rift->dp;

  for (size_t k = 0; k < sl.size(); k += RIFT_SLAB) {
    const PetscReal *s = &sl[k];
    const PetscInt   f = (PetscInt)s[0], d = f / 2, mask = (PetscInt)s[9];
    const PetscReal  thick = s[2];
    /* more than dp deep, and short of the outer layer by more than that: not water that hugs the wall's outside */
    auto inwall = [&](PetscReal z) { return z > 2 * half && z < thick - 3 * half; };
    if (!inwall(f % 2 ? x[d] - s[1] : s[1] - x[d])) continue;
    PetscBool in = PETSC_TRUE;
    for (PetscInt e = 0; e < rift->dim && in; e++) { /* along the box (a support short of a free end, a wall's top), or in a corner, as deep into that wall too */
      if (e == d) continue;
      const PetscBool wlo = (PetscBool)((mask >> (2 * e)) & 1), whi = (PetscBool)((mask >> (2 * e + 1)) & 1);
      const PetscReal blo = s[3 + e], bhi = s[6 + e];
      in = (PetscBool)((x[e] >= blo + (wlo ? 0 : rift->rc) && x[e] <= bhi - (whi ? 0 : rift->rc)) || (wlo && x[e] < blo && inwall(blo - x[e])) || (whi && x[e] > bhi && inwall(x[e] - bhi)));
    }
    if (in) return (PetscInt)(k / RIFT_SLAB);
  }
  return -1;
}

/*
  RiftWallLeakCheck_Private - at a rebuild: stops the run if an owned water particle lies inside the wall layers of
  a RiftAddWallLayers box, more than dp deep and more than 1.5 dp short of its outer side (so not water that went
  over the top and hugs the wall's outside), within the slab's extent (a support short of a wall's free end, its
  top; in a corner, as deep into the other wall): the wall leaks.  What goes over a wall's top never enters the slab below the top, so
  this tells a leak from an outflow that the position at the open face cannot (docs/boundaries.md).  Collective.
*/
PetscErrorCode RiftWallLeakCheck_Private(Rift rift, PetscInt step)
{
  const PetscInt   bs = rift->bs;
  PetscInt         bad = -1;
  const PetscReal *x;

  PetscFunctionBegin;
  if (rift->st->slabs.empty() || !rift->hasphase[RIFT_PHASE_WATER]) PetscFunctionReturn(0);
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++)
    if (rift->st->phase[i] == RIFT_PHASE_WATER && (bad < 0 || rift->st->gid[i] < rift->st->gid[bad]) && SlabHolding(rift, x + (size_t)i * bs + rift->xoff) >= 0) bad = i;
  PetscInt64 g;
  PetscReal  pos[4];
  PetscCall(RiftParticleLocate_Private(rift, bad, bad >= 0 ? x + (size_t)bad * bs + rift->xoff : NULL, &g, pos));
  if (g != INT64_MAX) { /* every rank has the position and the slabs, so every rank words the same message */
    const PetscReal *s = &rift->st->slabs[(size_t)SlabHolding(rift, pos) * RIFT_SLAB];
    const PetscInt   f = (PetscInt)s[0];
    char             msg[512];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "is inside the wall layers on the %s side of a wall box (%c between %g and %g): the wall leaks (the step is too large for the flow, the water too compressible for its load, or the wall too thin); lower -rift_cfl, raise -rift_water_c0 or add wall layers", RiftFaces[f], (char)('x' + f / 2), (double)PetscMin(s[1], f % 2 ? s[1] + s[2] : s[1] - s[2]), (double)PetscMax(s[1], f % 2 ? s[1] + s[2] : s[1] - s[2])));
    PetscCall(RiftParticleError(rift, bad, bad >= 0 ? x + (size_t)bad * bs + rift->xoff : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, step));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscFunctionReturn(0);
}
