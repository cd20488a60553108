/* Rift: the karst tunnel scene's own API (-rift_scene tunnel; src/scene/impls/tunnel). */
#ifndef RIFTTUNNEL_H
#define RIFTTUNNEL_H

#include <rift.h>

#if defined(__cplusplus)
extern "C" {
#endif

/** @brief RiftTunnelGeometry - the geometry of the tunnel scene as built (RiftTunnelGetGeometry() after RiftSetUp()
 * with -rift_scene tunnel; one source of truth for monitors).  Lengths in m. */
typedef struct {
  PetscReal W, H, yf, rc, hw, R, D, fill, xc, ycrown, ycave, yfill, K, S; /* S: factor on the particle strengths (-rift_tunnel_strength_scale) */
} RiftTunnelGeometry;
PETSC_EXTERN PetscErrorCode RiftTunnelGetGeometry(Rift rift, RiftTunnelGeometry *geo);
/** @brief RiftTunnelInOpening - whether (x, y) lies inside the horseshoe tunnel opening; the tunnel scene builds its
 * lattice with it, and monitors classify particles with it.  Not collective.
 * @param[in] g the geometry (RiftTunnelGetGeometry())
 * @param[in] x abscissa (m)
 * @param[in] y ordinate (m)
 * @return PETSC_TRUE inside the opening */
static inline PetscBool RiftTunnelInOpening(const RiftTunnelGeometry *g, PetscReal x, PetscReal y)
{
  const PetscReal dx = x - g->xc, dy = y - (g->yf + g->hw);
  return (PetscBool)((PetscAbsReal(dx) < g->rc && y > g->yf && y < g->yf + g->hw) || (y >= g->yf + g->hw && dx * dx + dy * dy < g->rc * g->rc));
}
/** @brief RiftTunnelInCave - whether (x, y) lies inside the cave circle of the tunnel scene.  Not collective.
 * @param[in] g the geometry (RiftTunnelGetGeometry())
 * @param[in] x abscissa (m)
 * @param[in] y ordinate (m)
 * @return PETSC_TRUE inside the cave */
static inline PetscBool RiftTunnelInCave(const RiftTunnelGeometry *g, PetscReal x, PetscReal y)
{
  const PetscReal dx = x - g->xc, dy = y - g->ycave;
  return (PetscBool)(dx * dx + dy * dy < g->R * g->R);
}

#if defined(__cplusplus)
}
#endif
#endif
