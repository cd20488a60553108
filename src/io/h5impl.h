/* Rift private: HDF5 helpers shared by the output series and the checkpoints. */
#ifndef RIFT_H5IMPL_H
#define RIFT_H5IMPL_H

#include <petscsys.h>
#include <hdf5.h>
#include <cstring>
#include <string>
#include <unistd.h>

#if !defined(H5_HAVE_PARALLEL)
  #error "Rift needs a parallel (MPI) build of HDF5; on Debian install libhdf5-openmpi-dev"
#endif

/* Turn a negative herr_t / hid_t / htri_t into a PETSc error on comm. */
#define RiftH5Call(comm, expr) \
  do { \
    if ((long long)(expr) < 0) \
      SETERRQ((comm), PETSC_ERR_LIB, "HDF5 call failed: %s; see the HDF5 error stack printed above (common causes: disk full, no write permission, file system without MPI-IO locking)", #expr); \
  } while (0)

/* Closes an HDF5 identifier on scope exit unless it has been closed explicitly. */
struct RiftH5Id {
  hid_t id = -1;
  RiftH5Id()   = default;
  RiftH5Id(const RiftH5Id &)            = delete;
  RiftH5Id &operator=(const RiftH5Id &) = delete;
  ~RiftH5Id()
  {
    if (id >= 0) (void)H5Idec_ref(id);
  }
};

/* Removes the temporary file (rank 0) if the write did not complete. */
struct TmpGuard {
  const std::string *path;
  bool               active;
  ~TmpGuard()
  {
    if (active) (void)unlink(path->c_str());
  }
};

/* Collective: if any rank passes a non-empty message, every rank raises the same error (the
   message of the lowest such rank), so that a problem seen on one rank never leaves the others
   waiting in a later collective call. */
static inline PetscErrorCode RiftIOAgree(MPI_Comm comm, const char localmsg[], PetscErrorCode code)
{
  PetscMPIInt rank, size, mine, first;
  char        msg[1024];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  mine = (localmsg && localmsg[0]) ? rank : size;
  PetscCallMPI(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm));
  if (first == size) PetscFunctionReturn(0);
  msg[0] = 0;
  if (rank == first) {
    std::strncpy(msg, localmsg, sizeof(msg) - 1);
    msg[sizeof(msg) - 1] = 0;
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, first, comm));
  SETERRQ(comm, code, "%s", msg);
}

/* Collective: create dataset name (N x bs, or N when oned) and write this rank's rows at offset. */
static inline PetscErrorCode RiftIOWriteDataset(MPI_Comm comm, hid_t file, hid_t dxpl, const char name[], hid_t mtype, hid_t ftype, hsize_t N, hsize_t bs, bool oned, hsize_t offset, hsize_t nlocal, const void *buf)
{
  RiftH5Id          fspace, mspace, dset;
  const int     r        = oned ? 1 : 2;
  hsize_t       dims[2]  = {N, bs};
  hsize_t       start[2] = {offset, 0};
  hsize_t       count[2] = {nlocal, bs};
  static double dummy    = 0;

  PetscFunctionBegin;
  RiftH5Call(comm, fspace.id = H5Screate_simple(r, dims, NULL));
  RiftH5Call(comm, dset.id = H5Dcreate2(file, name, ftype, fspace.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (N > 0) {
    if (nlocal > 0) {
      RiftH5Call(comm, H5Sselect_hyperslab(fspace.id, H5S_SELECT_SET, start, NULL, count, NULL));
      RiftH5Call(comm, mspace.id = H5Screate_simple(r, count, NULL));
    } else {
      /* take part in the collective write with an empty selection */
      RiftH5Call(comm, H5Sselect_none(fspace.id));
      RiftH5Call(comm, mspace.id = H5Scopy(fspace.id));
      RiftH5Call(comm, H5Sselect_none(mspace.id));
    }
    RiftH5Call(comm, H5Dwrite(dset.id, mtype, mspace.id, fspace.id, dxpl, nlocal > 0 ? buf : (const void *)&dummy));
  }
  RiftH5Call(comm, H5Dclose(dset.id));
  dset.id = -1;
  PetscFunctionReturn(0);
}

static inline PetscErrorCode RiftIOWriteAttribute(MPI_Comm comm, hid_t file, const char name[], hid_t mtype, hid_t ftype, const void *value)
{
  RiftH5Id space, attr;

  PetscFunctionBegin;
  RiftH5Call(comm, space.id = H5Screate(H5S_SCALAR));
  RiftH5Call(comm, attr.id = H5Acreate2(file, name, ftype, space.id, H5P_DEFAULT, H5P_DEFAULT));
  RiftH5Call(comm, H5Awrite(attr.id, mtype, value));
  RiftH5Call(comm, H5Aclose(attr.id));
  attr.id = -1;
  PetscFunctionReturn(0);
}

#endif
