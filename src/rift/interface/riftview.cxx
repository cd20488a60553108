/* RiftView() and RiftViewFromOptions(). */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

/**
  @brief RiftViewFromOptions - views the Rift with the viewer an option names, as PETSc's XxxViewFromOptions().

  With `-rift_view` (or the given option, after the Rift's prefix) the Rift is viewed on stdout; with a viewer
  spec, e.g. `-rift_view ascii:run.txt`, on that viewer.  RiftSetUp() and RiftSolve() view with `-rift_view` by
  themselves; this is for a program that wants a view at another moment or under another option name.

  @par Collective
  on the Rift's communicator.

  @param[in] rift the Rift
  @param[in] obj  an object whose prefix to use instead of the Rift's (or NULL)
  @param[in] name the option name, e.g. "-rift_view"

  @par Options Database Keys
  the option `name`: `<viewer>[:file[:format]]`

  @par Level
  intermediate

  @see RiftView(), PetscObjectViewFromOptions()
*/
PetscErrorCode RiftViewFromOptions(Rift rift, PetscObject obj, const char name[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectViewFromOptions((PetscObject)rift, obj, name));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftView - prints what the run is: scene, kernel, spacing, domain and, after RiftSetUp(), the particles per
 * phase, the decomposition, the physics modules, the fields, the memory per particle, the stable step, the
 * pre-stage, the output and the TS.
 *
 * Only ASCII viewers print anything.
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in] rift   the Rift
 * @param[in] viewer an ASCII viewer, or NULL for PETSC_VIEWER_STDOUT_ of the Rift's communicator
 *
 * @par Options Database Keys
 * - `-rift_view` - RiftSetUp() views the Rift on stdout
 *
 * @par Level
 * beginner
 *
 * @see RiftSetUp(), RiftSetFromOptions()
 */
PetscErrorCode RiftView(Rift rift, PetscViewer viewer)
{
  PetscBool iascii;
  MPI_Comm  comm;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectGetComm((PetscObject)rift, &comm));
  if (!viewer) PetscCall(PetscViewerASCIIGetStdout(comm, &viewer));
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &iascii));
  if (!iascii) PetscFunctionReturn(0);
  PetscCall(PetscObjectPrintClassNamePrefixType((PetscObject)rift, viewer));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(PetscViewerASCIIPrintf(viewer, "scene: %s, dimension %" PetscInt_FMT ", kernel %s (support %g h)\n", rift->scenetype, rift->dim, rift->kernel.name, (double)rift->kernel.f.support));
  if (rift->scene.view) { /* what the scene built */
    PetscCall(PetscViewerASCIIPushTab(viewer));
    PetscCall((*rift->scene.view)(rift, viewer));
    PetscCall(PetscViewerASCIIPopTab(viewer));
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "domain: [%g, %g] x [%g, %g]%s\n", (double)rift->lo[0], (double)rift->hi[0], (double)rift->lo[1], (double)rift->hi[1], rift->dim == 3 ? " x [..]" : ""));
  PetscCall(PetscViewerASCIIPrintf(viewer, "dp = %g, h = %g (h/dp = %g), support radius %g, wall layers %" PetscInt_FMT "\n", (double)rift->dp, (double)rift->h, (double)(rift->h / rift->dp), (double)rift->rc, rift->nlayers));
  if (rift->hph[RIFT_PHASE_WATER] != rift->hph[RIFT_PHASE_ROCK]) PetscCall(PetscViewerASCIIPrintf(viewer, "h per phase: water %g (h/dp %g), rock %g (h/dp %g); a water-rock pair uses the larger\n", (double)rift->hph[RIFT_PHASE_WATER], (double)(rift->hph[RIFT_PHASE_WATER] / rift->dp), (double)rift->hph[RIFT_PHASE_ROCK], (double)(rift->hph[RIFT_PHASE_ROCK] / rift->dp)));
  if (rift->setupcalled) {
    char sk[256] = "Verlet skins (in dp; a pair uses the mean):", piece0[64];
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
      if (rift->nphase[p]) {
        PetscCall(PetscSNPrintf(piece0, sizeof(piece0), " %s %g", RiftPhases[p], (double)rift->st->nb.skinph[p]));
        PetscCall(PetscStrlcat(sk, piece0, sizeof(sk)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", sk));
    size_t      bytes = 0;
    char line[1024], piece[256];
    PetscCall(PetscSNPrintf(line, sizeof(line), "particles: %" PetscInt64_FMT " total", rift->nglobal));
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
      if (rift->nphase[p]) {
        PetscCall(PetscSNPrintf(piece, sizeof(piece), ", %s %" PetscInt64_FMT, RiftPhases[p], rift->nphase[p]));
        PetscCall(PetscStrlcat(line, piece, sizeof(line)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(RiftOpenFacesView_Private(rift, viewer));
    PetscCall(RiftDecompView(rift, viewer));
    PetscCall(PetscSNPrintf(line, sizeof(line), "physics modules (in order):"));
    for (PetscInt k = 0; k < rift->nphys; k++) {
      PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s", ((PetscObject)rift->phys[k])->type_name));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(PetscViewerASCIIPushTab(viewer));
    for (PetscInt k = 0; k < rift->nphys; k++)
      if (rift->phys[k]->ops->view) PetscCall((*rift->phys[k]->ops->view)(rift->phys[k], viewer));
    PetscCall(PetscViewerASCIIPopTab(viewer));
    PetscCall(PetscSNPrintf(line, sizeof(line), "state (integrated): %" PetscInt_FMT " values per particle:", rift->bs));
    for (PetscInt c = 0; c < rift->nfield; c++)
      if (rift->field[c].flags & RIFT_FIELD_INTEGRATED) {
        PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s[%" PetscInt_FMT "]", rift->field[c].name, rift->field[c].bs));
        PetscCall(PetscStrlcat(line, piece, sizeof(line)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(PetscSNPrintf(line, sizeof(line), "fields (not integrated; m migrated, g ghosted, c checkpointed, w written):"));
    for (PetscInt c = 0; c < rift->nfield; c++) {
      const PetscInt fl = rift->field[c].flags;
      if (fl & RIFT_FIELD_INTEGRATED) continue;
      PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s[%" PetscInt_FMT "]%s%s%s%s%s", rift->field[c].name, rift->field[c].bs, fl ? " " : "", fl & RIFT_FIELD_MIGRATED ? "m" : "", fl & RIFT_FIELD_GHOSTED ? "g" : "", fl & RIFT_FIELD_CHECKPOINTED ? "c" : "", fl & RIFT_FIELD_WRITTEN ? "w" : ""));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    for (PetscInt p = 0; p < rift->npairstore; p++) {
      PetscCall(PetscSNPrintf(piece, sizeof(piece), "; pair store %s[%" PetscInt_FMT " per entry]", rift->st->pairs[p].name, rift->st->pairs[p].nv));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    bytes = rift->swarmbytes;
    PetscCall(PetscViewerASCIIPrintf(viewer, "swarm fields: %" PetscInt_FMT " (%s), %zu bytes per particle\n", rift->nswarmfields, rift->swarmfieldnames, bytes));
    {
      size_t    integ, per = RiftStoreBytes(rift, &integ);
      PetscReal nbr        = rift->nlocal ? (PetscReal)rift->st->nb.nbr.size() / rift->nlocal : 0;
      PetscCall(PetscViewerASCIIPrintf(viewer, "memory: %zu bytes per particle on rank 0 (%zu B of integrated state; %.1f neighbour entries each)\n", per, integ, (double)nbr));
    }
    if (rift->cfl_rock > 0 && rift->hasphase[RIFT_PHASE_ROCK]) PetscCall(PetscViewerASCIIPrintf(viewer, "gravity: (%g, %g%s); stable dt %g (CFL %g, of the rock %g; force %g)\n", (double)rift->g[0], (double)rift->g[1], rift->dim == 3 ? ", ..." : "", (double)rift->dtstable, (double)rift->cfl, (double)rift->cfl_rock, (double)rift->cforce));
    else PetscCall(PetscViewerASCIIPrintf(viewer, "gravity: (%g, %g%s); stable dt %g (CFL %g, force %g)\n", (double)rift->g[0], (double)rift->g[1], rift->dim == 3 ? ", ..." : "", (double)rift->dtstable, (double)rift->cfl, (double)rift->cforce));
    PetscCall(RiftRelaxView_Private(rift, viewer));
    if (rift->output) PetscCall(PetscViewerASCIIPrintf(viewer, "output: HDF5 + XDMF in %s every %g\n", rift->outdir, (double)rift->outinterval));
    PetscCall(TSView(rift->ts, viewer));
  }
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(0);
}
