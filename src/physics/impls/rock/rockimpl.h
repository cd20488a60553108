/* Private: what the rock module shares with the contact module (and the monitors). */
#ifndef RIFT_ROCKIMPL_H
#define RIFT_ROCKIMPL_H
#include <riftimpl.h>
#include <vector>

/* damage codes stored in the "damage" state component, entry 0 */
#define RIFT_ROCK_INTACT  0
#define RIFT_ROCK_TENSILE 1
#define RIFT_ROCK_SHEAR   2

/* kernel gradient correction (Randles & Libersky 1996; Bonet & Lok 1999): none, of the velocity
   gradient only, or also of the stress divergence (sum_b m_b (S_a B_a + S_b B_b) grad W_ab, with B
   from the previous step, kept in the state) */
typedef enum { RIFT_ROCK_CORRECTION_NONE, RIFT_ROCK_CORRECTION_VELOCITY, RIFT_ROCK_CORRECTION_FULL } RiftRockCorrection;
/* per-particle row of the packed prepare array: S B (D x D), R (NS) */
#define RIFT_ROCK_SR(D) ((D) * (D) + (D) * ((D) + 1) / 2)

typedef struct {
  RiftRockMaterial mat;
  PetscReal        K, G, c, Rt, sinphi, cosphi; /* bulk and shear moduli; reduced strengths */
  PetscReal        alpha, beta;                 /* artificial viscosity (PHYSICS.md §2) */
  PetscReal        as_eps, as_n;                /* artificial stress epsilon and exponent */
  PetscBool        failure;                     /* Mohr-Coulomb / tension cut-off on */
  PetscBool        gravity;                     /* the gravity module runs (reactions subtract m g) */
  RiftRockCorrection corr;                      /* kernel gradient correction */
  PetscInt         off_tau, off_dmg, off_body;  /* state offsets: deviatoric stress, [mode, t_fail], [body, group] */
  PetscInt         ntau;                        /* 4 in 2D (xx, yy, xy, zz), 6 in 3D */
  PetscInt         off_B;                       /* state offset of the correction matrix B (full correction) or -1 */
  std::vector<PetscReal> Bnew;                  /* B of the last rhs, by local index, for PostStep */
  /* packed (cell-ordered) per-particle data from prepare, owned + ghosts */
  std::vector<PetscReal> SR;   /* sigma/rho^2 and artificial stress R, NS each (NS = D(D+1)/2) */
  std::vector<PetscInt>  bkey; /* body if intact rock, -1 if broken, -2 if not rock: bonded iff equal and >= 0 */
  std::vector<PetscInt>  grp;  /* motion group (0 free) */
  PetscReal              react[RIFT_MAX_GROUPS][RIFT_MAX_DIM]; /* local reaction of the last rhs */
} Rock;

PETSC_INTERN PetscErrorCode RiftRockGetData_Private(Rift, Rock **);
PETSC_INTERN PetscErrorCode RiftContactGetEnergy_Private(Rift, PetscReal *);
#endif
