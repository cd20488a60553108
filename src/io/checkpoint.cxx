/* Checkpoint and restart.

   A checkpoint is one parallel HDF5 file holding, for every particle (rows in any order, keyed by
   global id): the packed state, phase, mass, the position at the last neighbour-list build, and
   the kick-drift-kick rates F^n with the point they were evaluated at; plus time, step, dt and
   the statistics the next step limit needs.  With the positions at build the restart rebuilds the
   very lists of the interrupted run, so N steps + restart + N steps is 2N steps bit for bit, on
   any number of ranks.  The file is written to a temporary name and renamed when complete. */
#include <rift/private/riftimpl.h>
#include "h5impl.h"
#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>
#include <algorithm>
#include <unistd.h>
#include <fcntl.h>

#define RIFT_CKPT_VERSION 2 /* 2: the particle store (fields besides the state, sparse pair entries) */

namespace
{

/* "position[2] velocity[2] density[1] | damage[2] body[2] | contact[4]": the integrated state, the other
   checkpointed fields and the pair stores, to refuse a checkpoint of another layout */
std::string Layout(Rift rift)
{
  std::string s, t;
  for (PetscInt c = 0; c < rift->nfield; c++) {
    const RiftField &f = rift->field[c];
    if (!(f.flags & RIFT_FIELD_CHECKPOINTED)) continue;
    std::string &o = (f.flags & RIFT_FIELD_INTEGRATED) ? s : t;
    if (!o.empty()) o += " ";
    o += std::string(f.name) + "[" + std::to_string((long long)f.bs) + "]";
  }
  if (!t.empty()) s += " | " + t;
  for (PetscInt p = 0; p < rift->npairstore; p++) s += std::string(p ? " " : " | pairs ") + rift->st->pairs[p].name + "[" + std::to_string((long long)rift->st->pairs[p].nv) + "]";
  return s;
}

PetscErrorCode WriteString(MPI_Comm comm, hid_t file, const char name[], const std::string &v)
{
  RiftH5Id type, space, attr;

  PetscFunctionBegin;
  RiftH5Call(comm, type.id = H5Tcopy(H5T_C_S1));
  RiftH5Call(comm, H5Tset_size(type.id, v.size() + 1));
  RiftH5Call(comm, space.id = H5Screate(H5S_SCALAR));
  RiftH5Call(comm, attr.id = H5Acreate2(file, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT));
  RiftH5Call(comm, H5Awrite(attr.id, type.id, v.c_str()));
  PetscFunctionReturn(0);
}

/* reads attribute name into *v; returns false (no error) when it is missing */
bool ReadString(hid_t file, const char name[], std::string *v)
{
  if (H5Aexists(file, name) <= 0) return false;
  hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  if (a < 0) return false;
  hid_t t  = H5Aget_type(a);
  bool  ok = t >= 0 && H5Tget_class(t) == H5T_STRING;
  if (ok) {
    size_t           n = H5Tget_size(t);
    std::vector<char> buf(n + 1, 0);
    hid_t            mt = H5Tcopy(H5T_C_S1);
    H5Tset_size(mt, n);
    ok = H5Aread(a, mt, buf.data()) >= 0;
    H5Tclose(mt);
    if (ok) *v = buf.data();
  }
  if (t >= 0) H5Tclose(t);
  H5Aclose(a);
  return ok;
}

bool ReadScalar(hid_t file, const char name[], hid_t mtype, void *v)
{
  if (H5Aexists(file, name) <= 0) return false;
  hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  if (a < 0) return false;
  bool ok = H5Aread(a, mtype, v) >= 0;
  H5Aclose(a);
  return ok;
}

/* rows [start, start + n) of an N x bs dataset (or N when bs = 1); msg set when it does not fit */
PetscErrorCode ReadRows(MPI_Comm comm, hid_t file, hid_t dxpl, const char name[], hid_t mtype, hsize_t N, hsize_t bs, hsize_t start, hsize_t n, void *buf, char *msg, size_t len)
{
  PetscFunctionBegin;
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) {
    std::snprintf(msg, len, "has no dataset \"%s\" (truncated or not written by this version of Rift)", name);
    PetscFunctionReturn(0);
  }
  RiftH5Id dset, fspace, mspace;
  RiftH5Call(comm, dset.id = H5Dopen2(file, name, H5P_DEFAULT));
  RiftH5Call(comm, fspace.id = H5Dget_space(dset.id));
  hsize_t dims[2] = {0, 0};
  int     r       = H5Sget_simple_extent_ndims(fspace.id);
  H5Sget_simple_extent_dims(fspace.id, dims, NULL);
  if (r != (bs == 1 ? 1 : 2) || dims[0] != N || (bs > 1 && dims[1] != bs)) {
    std::snprintf(msg, len, "dataset \"%s\" has shape %llu x %llu instead of %llu x %llu (damaged, or written for another scene)", name, (unsigned long long)dims[0], (unsigned long long)(r == 2 ? dims[1] : 1), (unsigned long long)N, (unsigned long long)bs);
    PetscFunctionReturn(0);
  }
  hsize_t st[2] = {start, 0}, ct[2] = {n, bs};
  static double dummy[1];
  if (n > 0) {
    RiftH5Call(comm, H5Sselect_hyperslab(fspace.id, H5S_SELECT_SET, st, NULL, ct, NULL));
    RiftH5Call(comm, mspace.id = H5Screate_simple(r, ct, NULL));
  } else {
    RiftH5Call(comm, H5Sselect_none(fspace.id));
    RiftH5Call(comm, mspace.id = H5Scopy(fspace.id));
    RiftH5Call(comm, H5Sselect_none(mspace.id));
  }
  if (H5Dread(dset.id, mtype, mspace.id, fspace.id, dxpl, n > 0 ? buf : (void *)dummy) < 0) std::snprintf(msg, len, "dataset \"%s\" cannot be read (the file is truncated or damaged)", name);
  PetscFunctionReturn(0);
}

std::string DefaultFile(Rift rift)
{
  std::string dir = rift->outdir[0] ? rift->outdir : ".";
  return dir + "/" + rift->scenetype + "_checkpoint.h5";
}
} // namespace

/**
 * @brief RiftCheckpointWrite - writes a checkpoint of the current state, from which -rift_restart continues the run
 * bit for bit, on any number of ranks.
 *
 * It holds every state component and checkpointed field, the pair stores, the positions at the last list build,
 * time, step, dt and the integrator's rates.  It is written to a temporary name in the same folder and renamed when
 * complete, so an interrupted write leaves the previous checkpoint intact.  RiftSolve() calls it every
 * -rift_checkpoint_interval steps and at the end, and the relaxation pre-stage writes its relaxed state with it.
 *
 * @par Collective
 * on the Rift's communicator: a parallel HDF5 write.
 *
 * @param[in] rift the Rift, after RiftSetUp()
 * @param[in] file the file; NULL or "": -rift_checkpoint_file, else `<output dir or .>/<scene>_checkpoint.h5`
 *
 * @par Options Database Keys
 * - `-rift_checkpoint_interval <0>` - steps between checkpoints (0: never)
 * - `-rift_checkpoint_file <file>` - the file when none is passed
 * - `-rift_restart <file>` - restart from a checkpoint (same scene and options)
 *
 * @par Level
 * intermediate
 *
 * @see RiftSolve(), RiftSetRelaxation(), RiftWriteOutput()
 */
PetscErrorCode RiftCheckpointWrite(Rift rift, const char file[])
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt    rank;
  const PetscInt nl = rift->nlocal, bs = rift->bs, dim = rift->dim;
  std::string    path = file && file[0] ? file : (rift->ckpt_file[0] ? rift->ckpt_file : DefaultFile(rift));
  char           msg[8192] = "";

  PetscFunctionBegin;
  PetscCheck(rift->setupcalled || rift->ts, comm, PETSC_ERR_ORDER, "RiftCheckpointWrite() after RiftSetUp()");
  PetscCall(PetscLogEventBegin(RIFT_Checkpoint, rift, 0, 0, 0));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const size_t      slash = path.find_last_of('/');
  const std::string tmp   = slash == std::string::npos ? "." + path + ".tmp" : path.substr(0, slash + 1) + "." + path.substr(slash + 1) + ".tmp";
  PetscInt64        n = nl, off = 0, N = 0;
  PetscCallMPI(MPI_Exscan(&n, &off, 1, MPIU_INT64, MPI_SUM, comm));
  if (rank == 0) off = 0;
  PetscCallMPI(MPI_Allreduce(&n, &N, 1, MPIU_INT64, MPI_SUM, comm));

  Vec       F0 = NULL, Yp = NULL;
  PetscBool fsal = PETSC_FALSE;
  PetscReal t = 0, dt = 0;
  PetscInt  step = 0;
  PetscCall(TSRiftKDKGetRates_Private(rift->ts, &F0, &Yp, &fsal));
  PetscCall(TSGetTime(rift->ts, &t));
  PetscCall(TSGetTimeStep(rift->ts, &dt));
  PetscCall(TSGetStepNumber(rift->ts, &step));

  {
    TmpGuard guard{&tmp, rank == 0};
    RiftH5Id fapl, fh, dxpl;
    RiftH5Call(comm, fapl.id = H5Pcreate(H5P_FILE_ACCESS));
    RiftH5Call(comm, H5Pset_fapl_mpio(fapl.id, comm, MPI_INFO_NULL));
    RiftH5Call(comm, fh.id = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id));
    RiftH5Call(comm, dxpl.id = H5Pcreate(H5P_DATASET_XFER));
    RiftH5Call(comm, H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE));
    int        ver = RIFT_CKPT_VERSION, idim = (int)dim, ibs = (int)bs, ifs = fsal ? 1 : 0, oidx = 0;
    int64_t    st64 = step, N64 = N;
    double     dv[12] = {(double)t, (double)dt, (double)rift->maxacc, (double)rift->nextout, (double)rift->dp, (double)rift->h, (double)rift->maxsignal[0], (double)rift->maxsignal[1], (double)rift->maxsignal[2], (double)rift->maxvisc[0], (double)rift->maxvisc[1], (double)rift->maxvisc[2]};
    const char *dn[12] = {"time", "dt", "maxacc", "nextout", "dp", "h", "maxsignal_water", "maxsignal_wall", "maxsignal_rock", "maxvisc_water", "maxvisc_wall", "maxvisc_rock"};
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "rift_checkpoint", H5T_NATIVE_INT, H5T_STD_I32LE, &ver));
    PetscCall(WriteString(comm, fh.id, "scene", rift->scenetype));
    PetscCall(WriteString(comm, fh.id, "layout", Layout(rift)));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "dim", H5T_NATIVE_INT, H5T_STD_I32LE, &idim));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "bs", H5T_NATIVE_INT, H5T_STD_I32LE, &ibs));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "fsal", H5T_NATIVE_INT, H5T_STD_I32LE, &ifs));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "step", H5T_NATIVE_INT64, H5T_STD_I64LE, &st64));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "nglobal", H5T_NATIVE_INT64, H5T_STD_I64LE, &N64));
    { /* open faces (docs/boundaries.md): the ids issued, the ids removed (every rank holds them all; rank 0 writes) and
         the booked counts and masses, so a restart continues the books bit for bit */
      int64_t nids = rift->nids, nr = (int64_t)rift->st->removed.size(), nrb = rift->nremovals;
      PetscCall(RiftIOWriteAttribute(comm, fh.id, "nids", H5T_NATIVE_INT64, H5T_STD_I64LE, &nids));
      PetscCall(RiftIOWriteAttribute(comm, fh.id, "removals", H5T_NATIVE_INT64, H5T_STD_I64LE, &nrb));
      PetscCall(RiftIOWriteAttribute(comm, fh.id, "removed_count", H5T_NATIVE_INT64, H5T_STD_I64LE, &nr));
      if (nr) PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "removed", H5T_NATIVE_INT64, H5T_STD_I64LE, (hsize_t)nr, 1, true, 0, rank == 0 ? (hsize_t)nr : 0, rift->st->removed.data()));
      for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
        const std::string nn = std::string("removed_n_") + RiftPhases[p], mn = std::string("removed_mass_") + RiftPhases[p];
        int64_t           c  = rift->nremoved[p];
        double            m  = (double)rift->mremoved[p];
        PetscCall(RiftIOWriteAttribute(comm, fh.id, nn.c_str(), H5T_NATIVE_INT64, H5T_STD_I64LE, &c));
        PetscCall(RiftIOWriteAttribute(comm, fh.id, mn.c_str(), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &m));
      }
    }
    if (rift->series) PetscCall(RiftIOSeriesGetIndex(rift->series, &oidx));
    PetscCall(RiftIOWriteAttribute(comm, fh.id, "output_index", H5T_NATIVE_INT, H5T_STD_I32LE, &oidx));
    for (int k = 0; k < 12; k++) PetscCall(RiftIOWriteAttribute(comm, fh.id, dn[k], H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &dv[k]));
    const hid_t itype = sizeof(PetscInt) == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT, iftype = sizeof(PetscInt) == 8 ? H5T_STD_I64LE : H5T_STD_I32LE;
    PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "gid", H5T_NATIVE_INT64, H5T_STD_I64LE, N, 1, true, off, nl, rift->st->gid.data()));
    PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "phase", itype, iftype, N, 1, true, off, nl, rift->st->phase.data()));
    PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "mass", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, 1, true, off, nl, rift->st->mass.data()));
    PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "xref", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, dim, false, off, nl, rift->st->nb.xref.data()));
    const PetscReal *x;
    PetscCall(VecGetArrayRead(rift->X, &x));
    PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "state", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, bs, false, off, nl, x));
    PetscCall(VecRestoreArrayRead(rift->X, &x));
    for (PetscInt c = 0; c < rift->nfield; c++) { /* the other checkpointed fields, owned rows */
      const RiftField &f = rift->field[c];
      if ((f.flags & RIFT_FIELD_INTEGRATED) || !(f.flags & RIFT_FIELD_CHECKPOINTED)) continue;
      const std::string dn = std::string("field_") + f.name;
      PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, dn.c_str(), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, f.bs, f.bs == 1, off, nl, rift->st->field[c].data())); /* one value: a 1-D dataset, as ReadRows expects */
    }
    for (PetscInt p = 0; p < rift->npairstore; p++) { /* pair entries: owner gid, partner gid, values */
      const RiftPairStore   &ps = rift->st->pairs[p];
      const PetscInt         W  = 2 + ps.nv;
      std::vector<PetscReal> rows((size_t)ps.Size() * W);
      for (PetscInt i = 0; i < nl; i++)
        for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) {
          rows[(size_t)e * W]     = (PetscReal)rift->st->gid[i];
          rows[(size_t)e * W + 1] = (PetscReal)ps.partner[e];
          for (PetscInt k = 0; k < ps.nv; k++) rows[(size_t)e * W + 2 + k] = ps.val[(size_t)e * ps.nv + k];
        }
      PetscInt64 ne = ps.Size(), eoff = 0, NE = 0;
      PetscCallMPI(MPI_Exscan(&ne, &eoff, 1, MPIU_INT64, MPI_SUM, comm));
      if (rank == 0) eoff = 0;
      PetscCallMPI(MPI_Allreduce(&ne, &NE, 1, MPIU_INT64, MPI_SUM, comm));
      const std::string dn = std::string("pairs_") + ps.name;
      PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, dn.c_str(), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, NE, W, false, eoff, ne, rows.data()));
      int64_t NE64 = NE;
      PetscCall(RiftIOWriteAttribute(comm, fh.id, (dn + "_count").c_str(), H5T_NATIVE_INT64, H5T_STD_I64LE, &NE64));
    }
    if (fsal) {
      const PetscReal *f, *y;
      PetscCall(VecGetArrayRead(F0, &f));
      PetscCall(VecGetArrayRead(Yp, &y));
      PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "rates", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, bs, false, off, nl, f));
      PetscCall(RiftIOWriteDataset(comm, fh.id, dxpl.id, "ratept", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, N, bs, false, off, nl, y));
      PetscCall(VecRestoreArrayRead(Yp, &y));
      PetscCall(VecRestoreArrayRead(F0, &f));
    }
    RiftH5Call(comm, H5Pclose(dxpl.id));
    dxpl.id = -1;
    RiftH5Call(comm, H5Fclose(fh.id));
    fh.id = -1;
    PetscCallMPI(MPI_Barrier(comm));
    if (rank == 0) { /* on disk before it takes the final name, and the name on disk after */
      const int fd = open(tmp.c_str(), O_RDONLY);
      if (fd < 0 || fsync(fd)) std::snprintf(msg, sizeof(msg), "Cannot sync checkpoint \"%s\" to disk: %s", tmp.c_str(), std::strerror(errno));
      if (fd >= 0) close(fd);
      if (!msg[0] && std::rename(tmp.c_str(), path.c_str())) std::snprintf(msg, sizeof(msg), "Cannot rename checkpoint \"%s\" to \"%s\": %s; check the permissions of its folder", tmp.c_str(), path.c_str(), std::strerror(errno));
      if (!msg[0]) {
        guard.active        = false;
        const std::string d = slash == std::string::npos ? "." : path.substr(0, slash + 1);
        const int         dfd = open(d.c_str(), O_RDONLY);
        if (dfd >= 0) (void)fsync(dfd), close(dfd);
      }
    } else guard.active = false;
    PetscCall(RiftIOAgree(comm, msg, PETSC_ERR_FILE_WRITE));
  }
  PetscCall(PetscLogEventEnd(RIFT_Checkpoint, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* In RiftSetUp, after the scene made its particles: replace them by the checkpoint's.  Refuses a
   file that is not HDF5, not a Rift checkpoint, truncated, or written for another scene. */
PetscErrorCode RiftCheckpointLoad(Rift rift)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt    rank, size;
  const char    *path = rift->restart_file;
  const PetscInt bs = rift->bs, dim = rift->dim;
  char           msg[8192] = "", m2[768] = "";
  int64_t        Nfile = 0; /* the particles in the file (the scene's less those removed through open faces) */

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_Checkpoint, rift, 0, 0, 0));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  /* rank 0 looks first, with the HDF5 error stack silenced: our message says what is wrong */
  H5E_auto2_t efunc;
  void       *edata;
  H5Eget_auto2(H5E_DEFAULT, &efunc, &edata);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (rank == 0) {
    if (access(path, R_OK)) std::snprintf(msg, sizeof(msg), "Cannot read restart file \"%s\": %s; give the path of a checkpoint written with -rift_checkpoint_interval", path, std::strerror(errno));
    else if (H5Fis_hdf5(path) <= 0) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" is not an HDF5 file (foreign, or truncated before its superblock); give a Rift checkpoint", path);
    else {
      hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
      if (f < 0) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" cannot be opened by HDF5 (truncated or damaged); use an earlier checkpoint", path);
      else {
        int ver = 0;
        if (!ReadScalar(f, "rift_checkpoint", H5T_NATIVE_INT, &ver)) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" is an HDF5 file but not a Rift checkpoint (no rift_checkpoint attribute); give a file written with -rift_checkpoint_interval", path);
        else if (ver != RIFT_CKPT_VERSION) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" is a version %d checkpoint; this Rift reads version %d", path, ver, RIFT_CKPT_VERSION);
        else {
          std::string scene, layout;
          int         d = 0, b = 0;
          int64_t     N = 0;
          double      dp = 0;
          ReadString(f, "scene", &scene);
          ReadString(f, "layout", &layout);
          ReadScalar(f, "dim", H5T_NATIVE_INT, &d);
          ReadScalar(f, "bs", H5T_NATIVE_INT, &b);
          ReadScalar(f, "nglobal", H5T_NATIVE_INT64, &N);
          ReadScalar(f, "dp", H5T_NATIVE_DOUBLE, &dp);
          Nfile = N;
          if (!ReadScalar(f, "nids", H5T_NATIVE_INT64, &N)) N = Nfile; /* the particles the scene made (before any left) */
          if (!(Nfile >= 0 && Nfile <= N)) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" holds %lld particles of %lld issued ids (damaged file)", path, (long long)Nfile, (long long)N);
          else if (scene != rift->scenetype || layout != Layout(rift) || d != dim || N != rift->nglobal || dp != (double)rift->dp)
            std::snprintf(msg, sizeof(msg), "Restart file \"%s\" was written for scene '%s' (%s, dimension %d, %lld particles, dp %g), but this run sets up scene '%s' (%s, dimension %d, %lld particles, dp %g): restart with the options of the run that wrote it", path, scene.c_str(), layout.c_str(), d, (long long)N, dp, rift->scenetype,
                          Layout(rift).c_str(), (int)dim, (long long)rift->nglobal, (double)rift->dp);
        }
        H5Fclose(f);
      }
    }
  }
  H5Eset_auto2(H5E_DEFAULT, efunc, edata);
  PetscCall(RiftIOAgree(comm, msg, PETSC_ERR_FILE_UNEXPECTED));

  /* every rank reads a contiguous share of the rows; the first redistribution sends them home */
  PetscCallMPI(MPI_Bcast(&Nfile, 1, MPI_INT64_T, 0, comm));
  const PetscInt64 nids = rift->nglobal, N = Nfile, s0 = N * rank / size, s1 = N * (rank + 1) / size;
  const PetscInt   n = (PetscInt)(s1 - s0);
  RiftStore       *st = rift->st;
  int              ifs = 0, oidx = 0;
  int64_t          step = 0;
  double           dv[10];
  const char      *dn[10] = {"time", "dt", "maxacc", "nextout", "maxsignal_water", "maxsignal_wall", "maxsignal_rock", "maxvisc_water", "maxvisc_wall", "maxvisc_rock"};
  Vec              Xn;
  PetscCall(RiftStateCreate(rift, n, &Xn));
  st->gid.resize(n);
  st->phase.resize(n);
  st->mass.resize(n);
  st->nb.xref.resize((size_t)n * dim);
  {
    RiftH5Id fapl, fh, dxpl;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    RiftH5Call(comm, fapl.id = H5Pcreate(H5P_FILE_ACCESS));
    RiftH5Call(comm, H5Pset_fapl_mpio(fapl.id, comm, MPI_INFO_NULL));
    fh.id = H5Fopen(path, H5F_ACC_RDONLY, fapl.id);
    H5Eset_auto2(H5E_DEFAULT, efunc, edata);
    PetscCheck(fh.id >= 0, comm, PETSC_ERR_FILE_READ, "Restart file \"%s\" cannot be opened collectively", path);
    RiftH5Call(comm, dxpl.id = H5Pcreate(H5P_DATASET_XFER));
    RiftH5Call(comm, H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE));
    bool ok = ReadScalar(fh.id, "fsal", H5T_NATIVE_INT, &ifs) && ReadScalar(fh.id, "step", H5T_NATIVE_INT64, &step) && ReadScalar(fh.id, "output_index", H5T_NATIVE_INT, &oidx);
    for (int k = 0; k < 10; k++) ok = ok && ReadScalar(fh.id, dn[k], H5T_NATIVE_DOUBLE, &dv[k]);
    const hid_t itype = sizeof(PetscInt) == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT;
    PetscReal  *x;
    PetscCall(VecGetArray(Xn, &x));
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    /* every rank makes every collective read (a failed read on one rank must not leave the
       others waiting); the first problem is kept and agreed on below */
    char e[6][768] = {"", "", "", "", "", ""};
    if (!ok) std::snprintf(e[0], sizeof(e[0]), "lacks time, step or dt attributes");
    PetscCall(ReadRows(comm, fh.id, dxpl.id, "gid", H5T_NATIVE_INT64, N, 1, s0, n, st->gid.data(), e[1], sizeof(e[1])));
    PetscCall(ReadRows(comm, fh.id, dxpl.id, "phase", itype, N, 1, s0, n, st->phase.data(), e[2], sizeof(e[2])));
    PetscCall(ReadRows(comm, fh.id, dxpl.id, "mass", H5T_NATIVE_DOUBLE, N, 1, s0, n, st->mass.data(), e[3], sizeof(e[3])));
    PetscCall(ReadRows(comm, fh.id, dxpl.id, "xref", H5T_NATIVE_DOUBLE, N, dim, s0, n, st->nb.xref.data(), e[4], sizeof(e[4])));
    PetscCall(ReadRows(comm, fh.id, dxpl.id, "state", H5T_NATIVE_DOUBLE, N, bs, s0, n, x, e[5], sizeof(e[5])));
    if (ifs) { /* the attribute is the same on every rank */
      char e2[2][768] = {"", ""};
      st->rates.resize((size_t)n * bs);
      st->ratept.resize((size_t)n * bs);
      PetscCall(ReadRows(comm, fh.id, dxpl.id, "rates", H5T_NATIVE_DOUBLE, N, bs, s0, n, st->rates.data(), e2[0], sizeof(e2[0])));
      PetscCall(ReadRows(comm, fh.id, dxpl.id, "ratept", H5T_NATIVE_DOUBLE, N, bs, s0, n, st->ratept.data(), e2[1], sizeof(e2[1])));
      for (int k = 0; k < 2; k++)
        if (!m2[0] && e2[k][0]) PetscCall(PetscStrncpy(m2, e2[k], sizeof(m2)));
    }
    for (PetscInt c = 0; c < rift->nfield; c++) { /* the other checkpointed fields */
      const RiftField &f = rift->field[c];
      if ((f.flags & RIFT_FIELD_INTEGRATED) || !(f.flags & RIFT_FIELD_CHECKPOINTED)) continue;
      const std::string dn = std::string("field_") + f.name;
      char              e3[768] = "";
      st->field[c].assign((size_t)n * f.bs, 0.0);
      PetscCall(ReadRows(comm, fh.id, dxpl.id, dn.c_str(), H5T_NATIVE_DOUBLE, N, f.bs, s0, n, st->field[c].data(), e3, sizeof(e3)));
      if (!m2[0] && e3[0]) PetscCall(PetscStrncpy(m2, e3, sizeof(m2)));
    }
    for (PetscInt p = 0; p < rift->npairstore; p++) { /* every rank reads all pair entries and keeps its particles' */
      RiftPairStore    &ps = st->pairs[p];
      const PetscInt    W  = 2 + ps.nv;
      const std::string dn = std::string("pairs_") + ps.name;
      int64_t           NE = 0;
      char              e3[768] = "";
      /* the attribute is the same on every rank, so every rank makes the same collective read or none */
      if (!ReadScalar(fh.id, (dn + "_count").c_str(), H5T_NATIVE_INT64, &NE) || NE < 0) {
        std::snprintf(e3, sizeof(e3), "lacks the entry count of the pair store %s (truncated or not written by this version of Rift)", ps.name);
        NE = 0;
      }
      std::vector<PetscReal> rows((size_t)NE * W);
      if (!e3[0] && NE > 0) PetscCall(ReadRows(comm, fh.id, dxpl.id, dn.c_str(), H5T_NATIVE_DOUBLE, (hsize_t)NE, W, 0, (hsize_t)NE, rows.data(), e3, sizeof(e3))); /* an empty store has nothing to read */
      if (!m2[0] && e3[0]) PetscCall(PetscStrncpy(m2, e3, sizeof(m2)));
      std::vector<std::pair<PetscInt64, PetscInt>> mine(n); /* (gid, local index), sorted */
      for (PetscInt i = 0; i < n; i++) mine[i] = {st->gid[i], i};
      std::sort(mine.begin(), mine.end());
      std::vector<std::pair<std::pair<PetscInt, PetscInt64>, PetscInt>> keep; /* ((local, partner), row) */
      for (PetscInt64 r = 0; r < NE; r++) {
        const PetscInt64 g  = (PetscInt64)rows[(size_t)r * W];
        auto             it = std::lower_bound(mine.begin(), mine.end(), std::make_pair(g, (PetscInt)-1));
        if (it != mine.end() && it->first == g) keep.push_back({{it->second, (PetscInt64)rows[(size_t)r * W + 1]}, (PetscInt)r});
      }
      std::sort(keep.begin(), keep.end());
      ps.start.assign((size_t)n + 1, 0);
      ps.partner.resize(keep.size());
      ps.val.resize(keep.size() * ps.nv);
      for (size_t k = 0; k < keep.size(); k++) {
        ps.start[keep[k].first.first + 1]++;
        ps.partner[k] = keep[k].first.second;
        for (PetscInt c = 0; c < ps.nv; c++) ps.val[k * ps.nv + c] = rows[(size_t)keep[k].second * W + 2 + c];
      }
      for (PetscInt i = 0; i < n; i++) ps.start[i + 1] += ps.start[i];
    }
    { /* the removed ids and the books of the open faces (absent in a file of a run without open faces: none) */
      int64_t NR = 0;
      char    e3[768] = "";
      if (!ReadScalar(fh.id, "removed_count", H5T_NATIVE_INT64, &NR)) NR = 0;
      int64_t nrb = 0;
      if (NR && ReadScalar(fh.id, "removals", H5T_NATIVE_INT64, &nrb)) rift->nremovals = (PetscInt)nrb;
      if (NR < 0 || NR != nids - N) {
        std::snprintf(e3, sizeof(e3), "lists %lld removed particles, but %lld of its %lld ids are missing (damaged file)", (long long)NR, (long long)(nids - N), (long long)nids);
        NR = 0;
      }
      st->removed.assign((size_t)NR, 0);
      if (!e3[0] && NR > 0) PetscCall(ReadRows(comm, fh.id, dxpl.id, "removed", H5T_NATIVE_INT64, (hsize_t)NR, 1, 0, (hsize_t)NR, st->removed.data(), e3, sizeof(e3)));
      if (!e3[0] && !std::is_sorted(st->removed.begin(), st->removed.end())) std::snprintf(e3, sizeof(e3), "lists its removed particles out of order (damaged file)");
      for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
        const std::string nn = std::string("removed_n_") + RiftPhases[p], mn = std::string("removed_mass_") + RiftPhases[p];
        int64_t           c  = 0;
        double            m  = 0;
        if (NR && !(ReadScalar(fh.id, nn.c_str(), H5T_NATIVE_INT64, &c) && ReadScalar(fh.id, mn.c_str(), H5T_NATIVE_DOUBLE, &m)) && !e3[0]) std::snprintf(e3, sizeof(e3), "lacks the counts of its removed particles (damaged file)");
        rift->nremoved[p] = c;
        rift->mremoved[p] = m;
        rift->nphase[p] -= c;
      }
      if (!m2[0] && e3[0]) PetscCall(PetscStrncpy(m2, e3, sizeof(m2)));
    }
    for (int k = 5; k >= 0; k--)
      if (e[k][0]) PetscCall(PetscStrncpy(m2, e[k], sizeof(m2)));
    H5Eset_auto2(H5E_DEFAULT, efunc, edata);
    PetscCall(VecRestoreArray(Xn, &x));
    if (m2[0]) std::snprintf(msg, sizeof(msg), "Restart file \"%s\" %s", path, m2);
    PetscCall(RiftIOAgree(comm, msg, PETSC_ERR_FILE_UNEXPECTED));
  }
  /* ids must be 0..N-1 exactly once and the phases known */
  {
    PetscInt bad = -1;
    for (PetscInt i = 0; i < n && bad < 0; i++)
      if (st->gid[i] < 0 || st->gid[i] >= nids || st->phase[i] < 0 || st->phase[i] >= RIFT_NUM_PHASES || !(st->mass[i] > 0)) bad = i;
    PetscInt gbad;
    PetscCallMPI(MPI_Allreduce(&bad, &gbad, 1, MPIU_INT, MPI_MAX, comm));
    PetscCheck(gbad < 0, comm, PETSC_ERR_FILE_UNEXPECTED, "Restart file \"%s\" holds an invalid particle id, phase or mass (damaged file)", path);
  }
  PetscCall(VecDestroy(&rift->X));
  rift->X      = Xn;
  rift->nlocal = n;
  rift->nghost = 0;
  for (PetscInt c = 0; c < rift->nfield; c++) /* per-step fields: recomputed by the first rhs */
    if (!(rift->field[c].flags & RIFT_FIELD_CHECKPOINTED)) st->field[c].assign((size_t)n * rift->field[c].bs, 0.0);
  PetscCall(DMSwarmSetLocalSizes(rift->swarm, n, 4));
  rift->nglobal = N;
  rift->nids    = nids;
  PetscCall(RiftCensus(rift, "in the restart file (damaged file)")); /* every id exactly once (but the removed: none) */
  rift->restarted     = PETSC_TRUE;
  rift->restart_fsal  = (PetscBool)(ifs != 0);
  rift->restart_t     = dv[0];
  rift->restart_dt    = dv[1];
  rift->restart_step  = (PetscInt)step;
  rift->maxacc        = dv[2];
  rift->nextout       = dv[3];
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) rift->maxsignal[p] = dv[4 + p], rift->maxvisc[p] = dv[7 + p];
  rift->restart_oidx  = oidx;
  PetscCall(PetscLogEventEnd(RIFT_Checkpoint, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* After the TS exists: the checkpoint's time, step, dt and KDK rates. */
PetscErrorCode RiftCheckpointRestoreTS(Rift rift)
{
  TS ts = rift->ts;

  PetscFunctionBegin;
  PetscCall(TSSetTime(ts, rift->restart_t));
  PetscCall(TSSetStepNumber(ts, rift->restart_step));
  PetscCall(TSSetTimeStep(ts, rift->restart_dt));
  PetscCall(TSSetUp(ts));
  if (rift->restart_fsal) {
    PetscCheck((PetscInt)rift->st->rates.size() == rift->nlocal * rift->bs && rift->st->ratept.size() == rift->st->rates.size(), PETSC_COMM_SELF, PETSC_ERR_PLIB, "Restart: %zu rates for %" PetscInt_FMT " particles", rift->st->rates.size(), rift->nlocal);
    PetscCall(TSRiftKDKSetRates_Private(ts, rift->st->rates.data(), rift->st->ratept.data()));
  }
  /* the pressures and other per-step fields, and the step statistics, as the interrupted run had
     them: from the rates' evaluation point (the KDK's predicted state), else from the state */
  {
    Vec       Y, F;
    PetscReal sig[RIFT_NUM_PHASES], acc = rift->maxacc, vis[RIFT_NUM_PHASES];
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) sig[p] = rift->maxsignal[p], vis[p] = rift->maxvisc[p];
    PetscCall(VecDuplicate(rift->X, &Y));
    PetscCall(VecDuplicate(rift->X, &F));
    if (rift->restart_fsal) {
      PetscReal *y;
      PetscCall(VecGetArray(Y, &y));
      for (size_t i = 0; i < rift->st->ratept.size(); i++) y[i] = rift->st->ratept[i];
      PetscCall(VecRestoreArray(Y, &y));
    } else PetscCall(VecCopy(rift->X, Y));
    PetscCall(RiftRHSFunction(ts, rift->restart_t, Y, F, rift));
    PetscCall(VecDestroy(&F));
    PetscCall(VecDestroy(&Y));
    rift->maxacc = acc; /* as saved: bit for bit */
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) rift->maxsignal[p] = sig[p], rift->maxvisc[p] = vis[p];
  }
  std::vector<PetscReal>().swap(rift->st->rates);
  std::vector<PetscReal>().swap(rift->st->ratept);
  rift->dtstable          = rift->restart_dt;
  rift->last_monitor_step = rift->restart_step; /* the interrupted run already reported this step */
  PetscFunctionReturn(0);
}
