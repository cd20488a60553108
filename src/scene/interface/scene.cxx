/* Scene registry: built-in scenes register here; users add theirs with RiftSceneRegister(). */
#include <rift/private/riftimpl.h>

/* the built-in scenes: one line each in scenes.def */
#define RIFT_SCENE(name, create) PETSC_INTERN PetscErrorCode create(Rift);
#include "../impls/scenes.def"
#undef RIFT_SCENE

PetscErrorCode RiftSceneRegisterAll(void)
{
  PetscFunctionBegin;
#define RIFT_SCENE(name, create) PetscCall(PetscFunctionListAdd(&RiftSceneList, name, create));
#include "../impls/scenes.def"
#undef RIFT_SCENE
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetDefaultFinalTime - the scene's final time (s), used unless -ts_max_time is given.
 *
 * Without a call the final time is 1 s.  Every built-in scene sets one, with an option of its own
 * (`-rift_<scene>_tmax`).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene (before RiftSetUp() creates the TS)
 * @param[in] t    the final time, positive
 *
 * @par Options Database Keys
 * - `-ts_max_time <t>` - overrides it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetUp(), RiftSolve()
 */
PetscErrorCode RiftSetDefaultFinalTime(Rift rift, PetscReal t)
{
  PetscFunctionBegin;
  PetscCheck(t > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Final time %g must be positive", (double)t);
  rift->default_tmax = t;
  PetscFunctionReturn(0);
}

/**
  @brief RiftSceneSetContext - gives the Rift a scene's private data (what it built, for its own API and view).

  Called by a scene's set-up function; the Rift destroys the data with `destroy` in RiftDestroy().  A program's
  own scene (RiftSceneRegister()) may keep its data here too.

  @par Not collective

  @param[in] rift    the Rift
  @param[in] ctx     the data
  @param[in] destroy frees it (NULL: the Rift does not)

  @par Options Database Keys
  none

  @par Level
  developer

  @see RiftSceneGetContext(), RiftSceneSetView(), RiftSceneRegister()
*/
PetscErrorCode RiftSceneSetContext(Rift rift, void *ctx, PetscErrorCode (*destroy)(void **))
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  if (rift->scene.destroy) PetscCall((*rift->scene.destroy)(&rift->scene.data));
  rift->scene.data    = ctx;
  rift->scene.destroy = destroy;
  PetscFunctionReturn(0);
}

/**
  @brief RiftSceneGetContext - the scene's private data (RiftSceneSetContext()).

  @par Not collective

  @param[in]  rift the Rift
  @param[out] ctx  the address of a pointer that receives the data (NULL if the scene set none)

  @par Options Database Keys
  none

  @par Level
  developer

  @see RiftSceneSetContext()
*/
PetscErrorCode RiftSceneGetContext(Rift rift, void *ctx)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscValidPointer(ctx, 2);
  *(void **)ctx = rift->scene.data;
  PetscFunctionReturn(0);
}

/**
  @brief RiftSceneSetView - the scene's part of RiftView(): what it built (its geometry, loads, materials).

  @par Not collective

  @param[in] rift the Rift
  @param[in] view prints on an ASCII viewer (called with the viewer's tab pushed)

  @par Options Database Keys
  -rift_view - views the Rift, the scene's part included

  @par Level
  developer

  @see RiftView(), RiftSceneSetContext()
*/
PetscErrorCode RiftSceneSetView(Rift rift, PetscErrorCode (*view)(Rift, PetscViewer))
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  rift->scene.view = view;
  PetscFunctionReturn(0);
}
