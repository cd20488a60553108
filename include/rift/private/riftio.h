/* Rift private: particle output series (one HDF5 file per output step + an XDMF index). */
#ifndef RIFTIO_H
#define RIFTIO_H

#include <petscsys.h>

typedef enum { RIFT_IO_REAL, RIFT_IO_INT, RIFT_IO_INT64 } RiftIOType;

/* One per-particle field: nlocal*bs values, particle-major (value c of particle i at data[i*bs+c]). */
typedef struct {
  const char *name;
  PetscInt    bs;
  RiftIOType  type;
  const void *data;
  const char *comps; /* bs > 1: the components' names, comma-separated (XDMF writes each as a scalar too), or NULL */
} RiftIOField;

typedef struct _n_RiftIOSeries *RiftIOSeries;

/* dir is created if missing; files are dir/basename_NNNNN.h5 and the index dir/basename.xmf */
PETSC_INTERN PetscErrorCode RiftIOSeriesCreate(MPI_Comm, const char dir[], const char basename[], RiftIOSeries *);
/* Collective.  Writes one file (to a temporary name, renamed when complete) holding
   /coordinates (N x 3, z = 0 in 2D), every field (N x bs, or N when bs = 1), and the attributes
   time and step on the root group; then rewrites the XDMF index the same way.  Refuses (with an
   error naming the field and particle) to write a non-finite real. */
PETSC_INTERN PetscErrorCode RiftIOSeriesWrite(RiftIOSeries, PetscReal time, PetscInt step, PetscInt dim, PetscInt nlocal, const PetscReal coords[], PetscInt nfields, const RiftIOField fields[]);
PETSC_INTERN PetscErrorCode RiftIOSeriesGetLastFile(RiftIOSeries, const char **);
PETSC_INTERN PetscErrorCode RiftIOSeriesGetIndex(RiftIOSeries, int *);
PETSC_INTERN PetscErrorCode RiftIOSeriesSetIndex(RiftIOSeries, int);
PETSC_INTERN PetscErrorCode RiftIOSeriesDestroy(RiftIOSeries *);

#endif
