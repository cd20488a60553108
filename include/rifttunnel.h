/* Rift: the karst tunnel scene's own API (-rift_scene tunnel; src/scene/impls/tunnel). */
#ifndef RIFTTUNNEL_H
#define RIFTTUNNEL_H

#include <rift.h>

#if defined(__cplusplus)
extern "C" {
#endif

/* Geometry of the tunnel scene as built (after RiftSetUp with -rift_scene tunnel; one source of truth for
   monitors): section W x H, tunnel floor y_f, crown radius r_c, wall height h_w, cave radius R, thickness D,
   fill fraction, tunnel axis x_c, crown top y_crown = y_f + h_w + r_c, cave centre y_cave = y_crown + D + R,
   initial water surface y_fill, strength reduction K. */
typedef struct {
  PetscReal W, H, yf, rc, hw, R, D, fill, xc, ycrown, ycave, yfill, K, S; /* S: factor on the particle strengths (-rift_tunnel_strength_scale) */
} RiftTunnelGeometry;
PETSC_EXTERN PetscErrorCode RiftTunnelGetGeometry(Rift, RiftTunnelGeometry *);
/* Whether (x, y) lies inside the horseshoe tunnel opening, or inside the cave circle: the scene builds its
   lattice with these, and monitors classify particles with them. */
static inline PetscBool RiftTunnelInOpening(const RiftTunnelGeometry *g, PetscReal x, PetscReal y)
{
  const PetscReal dx = x - g->xc, dy = y - (g->yf + g->hw);
  return (PetscBool)((PetscAbsReal(dx) < g->rc && y > g->yf && y < g->yf + g->hw) || (y >= g->yf + g->hw && dx * dx + dy * dy < g->rc * g->rc));
}
static inline PetscBool RiftTunnelInCave(const RiftTunnelGeometry *g, PetscReal x, PetscReal y)
{
  const PetscReal dx = x - g->xc, dy = y - g->ycave;
  return (PetscBool)(dx * dx + dy * dy < g->R * g->R);
}

#if defined(__cplusplus)
}
#endif
#endif
