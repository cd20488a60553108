/* Rift particle output series: one parallel HDF5 file per output step plus an XDMF 3 index.

   Every file is written collectively to dir/.basename_NNNNN.h5.tmp and renamed to
   dir/basename_NNNNN.h5 by rank 0 once it is closed, so a file under its final name is always
   complete.  The index dir/basename.xmf is rewritten (tmp + rename) after each file and refers
   to the data files by their bare names, so the output folder can be moved as a whole. */
#include <rift/private/riftio.h>
#include "h5impl.h"

#include <hdf5.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <new>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>


namespace
{
struct FieldInfo {
  std::string name;
  PetscInt    bs;
  RiftIOType  type;
};

struct Entry {
  std::string            file; /* bare file name, relative to the series directory */
  double                 time;
  PetscInt64             step;
  PetscInt64             N;
  std::vector<FieldInfo> fields;
};


PetscLogEvent RIFT_IO_SeriesWrite = 0;
} // namespace

struct _n_RiftIOSeries {
  MPI_Comm           comm = MPI_COMM_NULL;
  PetscMPIInt        rank = 0, size = 1;
  std::string        dir, basename;
  int                index = 0; /* index of the next file */
  std::vector<Entry> entries;
  std::string        lastfile; /* full path of the last complete file, empty if none */
  std::map<std::string, std::vector<std::string>> comps; /* a field's component names, from its writes (the index of a restart too) */
};

static const char *RiftIOTypeName(RiftIOType t)
{
  switch (t) {
  case RIFT_IO_REAL:
    return "real";
  case RIFT_IO_INT:
    return "int";
  case RIFT_IO_INT64:
    return "int64";
  }
  return "unknown";
}

static size_t RiftIOTypeSize(RiftIOType t)
{
  switch (t) {
  case RIFT_IO_REAL:
    return sizeof(PetscReal);
  case RIFT_IO_INT:
    return sizeof(PetscInt);
  case RIFT_IO_INT64:
    return sizeof(PetscInt64);
  }
  return 0;
}

/* memory type and file type of a field */
static void RiftIOH5Types(RiftIOType t, hid_t *mtype, hid_t *ftype)
{
  *mtype = *ftype = -1;
  switch (t) {
  case RIFT_IO_REAL:
    *mtype = H5T_NATIVE_DOUBLE;
    *ftype = H5T_IEEE_F64LE;
    break;
  case RIFT_IO_INT:
    *mtype = sizeof(PetscInt) == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT;
    *ftype = sizeof(PetscInt) == 8 ? H5T_STD_I64LE : H5T_STD_I32LE;
    break;
  case RIFT_IO_INT64:
    *mtype = H5T_NATIVE_INT64;
    *ftype = H5T_STD_I64LE;
    break;
  }
}

static std::string RiftIOXMLEscape(const std::string &s)
{
  std::string r;
  for (char c : s) {
    switch (c) {
    case '&':
      r += "&amp;";
      break;
    case '<':
      r += "&lt;";
      break;
    case '>':
      r += "&gt;";
      break;
    case '"':
      r += "&quot;";
      break;
    case '\'':
      r += "&apos;";
      break;
    default:
      r += c;
    }
  }
  return r;
}

/* mkdir -p; returns 0 or an errno value, with the failing prefix in *failed */
static int RiftIOMkdirP(const std::string &dir, std::string *failed)
{
  std::string path;
  size_t      pos = 0;
  while (pos <= dir.size()) {
    size_t next = dir.find('/', pos);
    if (next == std::string::npos) next = dir.size();
    path = dir.substr(0, next);
    pos  = next + 1;
    if (path.empty() || path == "." || path == "..") continue;
    if (mkdir(path.c_str(), 0777) && errno != EEXIST) {
      *failed = path;
      return errno;
    }
  }
  struct stat st;
  if (stat(dir.c_str(), &st)) {
    *failed = dir;
    return errno;
  }
  if (!S_ISDIR(st.st_mode)) {
    *failed = dir;
    return ENOTDIR;
  }
  if (access(dir.c_str(), W_OK | X_OK)) {
    *failed = dir;
    return errno;
  }
  return 0;
}

PetscErrorCode RiftIOSeriesCreate(MPI_Comm comm, const char dir[], const char basename[], RiftIOSeries *series)
{
  RiftIOSeries s;
  char         msg[1024] = "";

  PetscFunctionBegin;
  PetscCheck(series, comm, PETSC_ERR_ARG_NULL, "RiftIOSeriesCreate: NULL output pointer; pass the address of a RiftIOSeries");
  *series = NULL;
  PetscCheck(dir && dir[0], comm, PETSC_ERR_ARG_WRONG, "RiftIOSeriesCreate: empty output directory; pass \".\" for the current directory");
  PetscCheck(basename && basename[0], comm, PETSC_ERR_ARG_WRONG, "RiftIOSeriesCreate: empty basename; pass a file name stem such as \"particles\"");
  PetscCheck(!std::strchr(basename, '/'), comm, PETSC_ERR_ARG_WRONG, "RiftIOSeriesCreate: basename \"%s\" contains '/'; put directories into the dir argument instead", basename);
  if (!RIFT_IO_SeriesWrite) {
    PetscClassId cid;
    PetscCall(PetscClassIdRegister("Rift IO", &cid));
    PetscCall(PetscLogEventRegister("RiftIOSeriesWrite", cid, &RIFT_IO_SeriesWrite));
  }

  s = new (std::nothrow) _n_RiftIOSeries();
  PetscCheck(s, PETSC_COMM_SELF, PETSC_ERR_MEM, "RiftIOSeriesCreate: out of memory");
  s->dir      = dir;
  s->basename = basename;
  while (s->dir.size() > 1 && s->dir.back() == '/') s->dir.pop_back();
  PetscCall(PetscCommDuplicate(comm, &s->comm, NULL));
  PetscCallMPI(MPI_Comm_rank(s->comm, &s->rank));
  PetscCallMPI(MPI_Comm_size(s->comm, &s->size));

  if (s->rank == 0) {
    std::string failed;
    int         err = RiftIOMkdirP(s->dir, &failed);
    if (err) std::snprintf(msg, sizeof(msg), "RiftIOSeriesCreate: cannot create or write to output directory \"%s\" (at \"%s\": %s); choose a writable location or fix the permissions", s->dir.c_str(), failed.c_str(), std::strerror(err));
  }
  {
    PetscErrorCode ierr = RiftIOAgree(s->comm, msg, PETSC_ERR_FILE_OPEN);
    if (ierr) {
      PetscCall(PetscCommDestroy(&s->comm));
      delete s;
      PetscCall(ierr);
    }
  }
  *series = s;
  PetscFunctionReturn(0);
}

/* Argument checks, made collective; also checks that every rank passes the same field list. */
static PetscErrorCode RiftIOSeriesCheckArgs(RiftIOSeries s, PetscInt step, PetscInt dim, PetscInt nlocal, const PetscReal coords[], PetscInt nfields, const RiftIOField fields[])
{
  char        msg[1024] = "";
  std::string sig;

  PetscFunctionBegin;
  if (dim != 2 && dim != 3) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: dim = %" PetscInt_FMT " on rank %d; only 2 or 3 is supported", dim, s->rank);
  else if (nlocal < 0) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: nlocal = %" PetscInt_FMT " on rank %d is negative; pass the number of particles owned by this rank", nlocal, s->rank);
  else if (nlocal > 0 && !coords) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: coords is NULL on rank %d with nlocal = %" PetscInt_FMT "; pass nlocal*dim coordinates", s->rank, nlocal);
  else if (nfields < 0 || (nfields > 0 && !fields)) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: nfields = %" PetscInt_FMT " with fields %s on rank %d; pass nfields >= 0 and an array of that many RiftIOField", nfields, fields ? "non-NULL" : "NULL", s->rank);
  else {
    for (PetscInt f = 0; f < nfields && !msg[0]; ++f) {
      const RiftIOField *F = &fields[f];
      if (!F->name || !F->name[0]) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field %" PetscInt_FMT " on rank %d has no name; give every field a name", f, s->rank);
      else if (std::strchr(F->name, '/') || !std::strcmp(F->name, ".")) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field name \"%s\" is not a valid HDF5 dataset name; do not use '/' or \".\"", F->name);
      else if (!std::strcmp(F->name, "coordinates")) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field name \"coordinates\" is reserved for the particle positions; rename the field");
      else if (F->bs < 1) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field \"%s\" has block size %" PetscInt_FMT "; it must be at least 1", F->name, F->bs);
      else if (F->type != RIFT_IO_REAL && F->type != RIFT_IO_INT && F->type != RIFT_IO_INT64) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field \"%s\" has unknown type %d; use RIFT_IO_REAL, RIFT_IO_INT or RIFT_IO_INT64", F->name, (int)F->type);
      else if (nlocal > 0 && !F->data) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field \"%s\" has NULL data on rank %d with nlocal = %" PetscInt_FMT "; pass nlocal*bs values", F->name, s->rank, nlocal);
      else
        for (PetscInt g = 0; g < f; ++g)
          if (!std::strcmp(fields[g].name, F->name)) {
            std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: field name \"%s\" is used twice (fields %" PetscInt_FMT " and %" PetscInt_FMT "); field names must be unique", F->name, g, f);
            break;
          }
    }
  }
  PetscCall(RiftIOAgree(s->comm, msg, PETSC_ERR_ARG_WRONG));

  /* same dim, step and field list on every rank */
  sig = "dim=" + std::to_string(dim) + " step=" + std::to_string((long long)step) + " fields:";
  for (PetscInt f = 0; f < nfields; ++f) sig += std::string(" ") + fields[f].name + "(bs=" + std::to_string(fields[f].bs) + "," + RiftIOTypeName(fields[f].type) + ")";
  if (s->size > 1) {
    long long   len = (long long)sig.size();
    PetscMPIInt ilen;
    std::string root;
    PetscCallMPI(MPI_Bcast(&len, 1, MPI_LONG_LONG, 0, s->comm));
    PetscCall(PetscMPIIntCast((PetscInt64)len, &ilen));
    root = s->rank == 0 ? sig : std::string((size_t)len, ' ');
    PetscCallMPI(MPI_Bcast(&root[0], ilen, MPI_CHAR, 0, s->comm));
    if (root != sig) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: ranks disagree on the output layout: rank 0 has [%.400s] but rank %d has [%.400s]; every rank must pass the same dim, step and fields (in the same order)", root.c_str(), s->rank, sig.c_str());
    PetscCall(RiftIOAgree(s->comm, msg, PETSC_ERR_ARG_INCOMP));
  }
  PetscFunctionReturn(0);
}

/* Collective check that every real value to be written is finite. */
static PetscErrorCode RiftIOSeriesCheckFinite(RiftIOSeries s, PetscReal time, PetscInt step, PetscInt dim, PetscInt nlocal, const PetscReal coords[], PetscInt nfields, const RiftIOField fields[])
{
  char       msg[1024] = "";
  PetscInt64 nbad      = 0, nbadall;
  PetscInt   bfield = -2, bi = -1, bc = -1;
  PetscReal  bval   = 0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < nlocal * dim; ++i)
    if (!std::isfinite(coords[i])) {
      if (!nbad) {
        bfield = -1;
        bi     = i / dim;
        bc     = i % dim;
        bval   = coords[i];
      }
      ++nbad;
    }
  for (PetscInt f = 0; f < nfields; ++f) {
    if (fields[f].type != RIFT_IO_REAL) continue;
    const PetscReal *v  = (const PetscReal *)fields[f].data;
    const PetscInt   bs = fields[f].bs;
    for (PetscInt i = 0; i < nlocal * bs; ++i)
      if (!std::isfinite(v[i])) {
        if (!nbad) {
          bfield = f;
          bi     = i / bs;
          bc     = i % bs;
          bval   = v[i];
        }
        ++nbad;
      }
  }
  PetscCallMPI(MPI_Allreduce(&nbad, &nbadall, 1, MPIU_INT64, MPI_SUM, s->comm));
  if (!nbadall) PetscFunctionReturn(0);
  if (nbad)
    std::snprintf(msg, sizeof(msg),
                  "RiftIOSeriesWrite: %s%s%s component %" PetscInt_FMT " of local particle %" PetscInt_FMT " on rank %d is %s (%lld non-finite values on all ranks); nothing was written for step %" PetscInt_FMT " (time %g). The simulation has probably become unstable: reduce the time step or check the initial state",
                  bfield < 0 ? "coordinate" : "field \"", bfield < 0 ? "" : fields[bfield].name, bfield < 0 ? "" : "\"", bc, bi, s->rank, std::isnan(bval) ? "NaN" : (bval > 0 ? "+Inf" : "-Inf"), (long long)nbadall, step, (double)time);
  PetscCall(RiftIOAgree(s->comm, msg, PETSC_ERR_FP));
  PetscFunctionReturn(0);
}

/* Collective: write the whole HDF5 file at path. */
static PetscErrorCode RiftIOWriteFile(RiftIOSeries s, const std::string &path, PetscReal time, PetscInt step, PetscInt dim, PetscInt nlocal, const PetscReal coords[], PetscInt nfields, const RiftIOField fields[], PetscInt64 N, PetscInt64 offset)
{
  MPI_Comm               comm = s->comm;
  RiftH5Id                   fapl, file, dxpl;
  std::vector<PetscReal> xyz;
  const PetscReal       *cbuf = coords;
  double                 t    = (double)time;
  int64_t                st   = (int64_t)step;
  int                    d    = (int)dim;

  PetscFunctionBegin;
  RiftH5Call(comm, fapl.id = H5Pcreate(H5P_FILE_ACCESS));
  RiftH5Call(comm, H5Pset_fapl_mpio(fapl.id, comm, MPI_INFO_NULL));
  RiftH5Call(comm, H5Pset_all_coll_metadata_ops(fapl.id, 1));
  RiftH5Call(comm, H5Pset_coll_metadata_write(fapl.id, 1));
  RiftH5Call(comm, file.id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id));
  RiftH5Call(comm, dxpl.id = H5Pcreate(H5P_DATASET_XFER));
  RiftH5Call(comm, H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE));

  PetscCall(RiftIOWriteAttribute(comm, file.id, "time", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &t));
  PetscCall(RiftIOWriteAttribute(comm, file.id, "step", H5T_NATIVE_INT64, H5T_STD_I64LE, &st));
  PetscCall(RiftIOWriteAttribute(comm, file.id, "dim", H5T_NATIVE_INT, H5T_STD_I32LE, &d));

  if (dim == 2 && nlocal > 0) {
    try {
      xyz.resize((size_t)nlocal * 3);
    } catch (const std::bad_alloc &) {
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_MEM, "RiftIOSeriesWrite: out of memory packing %" PetscInt_FMT " coordinates", nlocal);
    }
    for (PetscInt i = 0; i < nlocal; ++i) {
      xyz[3 * i + 0] = coords[2 * i + 0];
      xyz[3 * i + 1] = coords[2 * i + 1];
      xyz[3 * i + 2] = 0;
    }
    cbuf = xyz.data();
  }
  PetscCall(RiftIOWriteDataset(comm, file.id, dxpl.id, "coordinates", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, (hsize_t)N, 3, false, (hsize_t)offset, (hsize_t)nlocal, cbuf));
  std::vector<PetscReal>().swap(xyz);

  for (PetscInt f = 0; f < nfields; ++f) {
    hid_t mtype = -1, ftype = -1;
    RiftIOH5Types(fields[f].type, &mtype, &ftype);
    PetscCall(RiftIOWriteDataset(comm, file.id, dxpl.id, fields[f].name, mtype, ftype, (hsize_t)N, (hsize_t)fields[f].bs, fields[f].bs == 1, (hsize_t)offset, (hsize_t)nlocal, fields[f].data));
  }

  RiftH5Call(comm, H5Pclose(dxpl.id));
  dxpl.id = -1;
  RiftH5Call(comm, H5Fclose(file.id));
  file.id = -1;
  RiftH5Call(comm, H5Pclose(fapl.id));
  fapl.id = -1;
  PetscFunctionReturn(0);
}

/* Rank 0 only: write the XDMF index to path; returns 0 or an errno value. */
static int RiftIOWriteXDMF(RiftIOSeries s, const std::string &path)
{
  FILE *fp = std::fopen(path.c_str(), "w");
  if (!fp) return errno ? errno : EIO;
  std::fprintf(fp, "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n");
  std::fprintf(fp, "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>\n");
  std::fprintf(fp, "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", RiftIOXMLEscape(s->basename).c_str());
  for (const Entry &e : s->entries) {
    const std::string file = RiftIOXMLEscape(e.file);
    const long long   N    = (long long)e.N;
    std::fprintf(fp, "      <Grid Name=\"step_%lld\" GridType=\"Uniform\">\n", (long long)e.step);
    std::fprintf(fp, "        <Time Value=\"%.17g\"/>\n", e.time);
    std::fprintf(fp, "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" NodesPerElement=\"1\"/>\n", N);
    std::fprintf(fp, "        <Geometry GeometryType=\"XYZ\">\n");
    std::fprintf(fp, "          <DataItem Dimensions=\"%lld 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/coordinates</DataItem>\n", N, file.c_str());
    std::fprintf(fp, "        </Geometry>\n");
    for (const FieldInfo &f : e.fields) {
      const std::string name  = RiftIOXMLEscape(f.name);
      const char       *atype = f.bs == 1 ? "Scalar" : (f.bs == 3 ? "Vector" : "Matrix");
      const char       *ntype = f.type == RIFT_IO_REAL ? "Float" : "Int";
      char              dims[64];
      if (f.bs == 1) std::snprintf(dims, sizeof(dims), "%lld", N);
      else std::snprintf(dims, sizeof(dims), "%lld %lld", N, (long long)f.bs);
      std::fprintf(fp, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", name.c_str(), atype);
      std::fprintf(fp, "          <DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:/%s</DataItem>\n", dims, ntype, (int)RiftIOTypeSize(f.type), file.c_str(), name.c_str());
      std::fprintf(fp, "        </Attribute>\n");
      auto cn = s->comps.find(f.name);
      if (cn != s->comps.end() && (PetscInt)cn->second.size() == f.bs) /* each component as a named scalar, for ParaView */
        for (PetscInt c = 0; c < f.bs; c++) {
          std::fprintf(fp, "        <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n", RiftIOXMLEscape(cn->second[c]).c_str());
          std::fprintf(fp, "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"%lld 1\" Type=\"HyperSlab\">\n", N);
          std::fprintf(fp, "            <DataItem Dimensions=\"3 2\" Format=\"XML\">0 %lld 1 1 %lld 1</DataItem>\n", (long long)c, N);
          std::fprintf(fp, "            <DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:/%s</DataItem>\n", dims, ntype, (int)RiftIOTypeSize(f.type), file.c_str(), name.c_str());
          std::fprintf(fp, "          </DataItem>\n");
          std::fprintf(fp, "        </Attribute>\n");
        }
    }
    std::fprintf(fp, "      </Grid>\n");
  }
  std::fprintf(fp, "    </Grid>\n  </Domain>\n</Xdmf>\n");
  int err = std::ferror(fp) ? (errno ? errno : EIO) : 0;
  if (std::fflush(fp) && !err) err = errno ? errno : EIO;
  if (std::fclose(fp) && !err) err = errno ? errno : EIO;
  return err;
}

PetscErrorCode RiftIOSeriesWrite(RiftIOSeries s, PetscReal time, PetscInt step, PetscInt dim, PetscInt nlocal, const PetscReal coords[], PetscInt nfields, const RiftIOField fields[])
{
  PetscInt64  n = nlocal, offset = 0, N = 0;
  char        name[PETSC_MAX_PATH_LEN], msg[1024] = "";
  std::string file, tmp, final;
  Entry       entry;

  PetscFunctionBegin;
  PetscCheck(s, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "RiftIOSeriesWrite: NULL series; create it with RiftIOSeriesCreate()");
  PetscCall(RiftIOSeriesCheckArgs(s, step, dim, nlocal, coords, nfields, fields));
  PetscCall(RiftIOSeriesCheckFinite(s, time, step, dim, nlocal, coords, nfields, fields));
  PetscCall(PetscLogEventBegin(RIFT_IO_SeriesWrite, 0, 0, 0, 0));

  PetscCallMPI(MPI_Exscan(&n, &offset, 1, MPIU_INT64, MPI_SUM, s->comm));
  if (s->rank == 0) offset = 0;
  PetscCallMPI(MPI_Allreduce(&n, &N, 1, MPIU_INT64, MPI_SUM, s->comm));

  std::snprintf(name, sizeof(name), "%s_%05d.h5", s->basename.c_str(), s->index);
  file  = name;
  final = s->dir + "/" + file;
  tmp   = s->dir + "/." + file + ".tmp";

  {
    TmpGuard guard{&tmp, s->rank == 0};
    PetscCall(RiftIOWriteFile(s, tmp, time, step, dim, nlocal, coords, nfields, fields, N, offset));
    PetscCallMPI(MPI_Barrier(s->comm));
    if (s->rank == 0 && std::rename(tmp.c_str(), final.c_str())) std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: cannot rename \"%s\" to \"%s\": %s; check the permissions of the output directory", tmp.c_str(), final.c_str(), std::strerror(errno));
    else guard.active = false;
    PetscCall(RiftIOAgree(s->comm, msg, PETSC_ERR_FILE_WRITE));
  }

  /* the data file is complete: record it, then rewrite the index */
  entry.file = file;
  entry.time = (double)time;
  entry.step = step;
  entry.N    = N;
  try {
    for (PetscInt f = 0; f < nfields; ++f) {
      entry.fields.push_back(FieldInfo{fields[f].name, fields[f].bs, fields[f].type});
      if (fields[f].comps && fields[f].bs > 1) { /* "a,b,c" */
        std::vector<std::string> names;
        std::string              all = fields[f].comps, one;
        for (size_t k = 0; k <= all.size(); k++) {
          if (k == all.size() || all[k] == ',') names.push_back(one), one.clear();
          else one += all[k];
        }
        if ((PetscInt)names.size() == fields[f].bs) s->comps[fields[f].name] = names;
      }
    }
    s->entries.push_back(entry);
  } catch (const std::bad_alloc &) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_MEM, "RiftIOSeriesWrite: out of memory recording the series entry");
  }
  s->lastfile = final;
  s->index++;

  if (s->rank == 0) {
    const std::string xmf    = s->dir + "/" + s->basename + ".xmf";
    const std::string xmftmp = s->dir + "/." + s->basename + ".xmf.tmp";
    int               err    = RiftIOWriteXDMF(s, xmftmp);
    if (err) {
      std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: cannot write the XDMF index \"%s\": %s; the data file \"%s\" is complete, but check the disk space and permissions", xmftmp.c_str(), std::strerror(err), final.c_str());
      (void)unlink(xmftmp.c_str());
    } else if (std::rename(xmftmp.c_str(), xmf.c_str())) {
      std::snprintf(msg, sizeof(msg), "RiftIOSeriesWrite: cannot rename \"%s\" to \"%s\": %s; check the permissions of the output directory", xmftmp.c_str(), xmf.c_str(), std::strerror(errno));
      (void)unlink(xmftmp.c_str());
    }
  }
  PetscCall(RiftIOAgree(s->comm, msg, PETSC_ERR_FILE_WRITE));
  PetscCall(PetscLogEventEnd(RIFT_IO_SeriesWrite, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftIOSeriesGetLastFile(RiftIOSeries s, const char **file)
{
  PetscFunctionBegin;
  PetscCheck(file, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "RiftIOSeriesGetLastFile: NULL output pointer; pass the address of a const char *");
  PetscCheck(s, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "RiftIOSeriesGetLastFile: NULL series; create it with RiftIOSeriesCreate()");
  *file = s->lastfile.empty() ? NULL : s->lastfile.c_str();
  PetscFunctionReturn(0);
}

PetscErrorCode RiftIOSeriesGetIndex(RiftIOSeries s, int *index)
{
  PetscFunctionBegin;
  *index = s->index;
  PetscFunctionReturn(0);
}

namespace
{
herr_t CollectField(hid_t loc, const char *name, const H5L_info_t *, void *ctx)
{
  Entry *e = (Entry *)ctx;
  hid_t  d = H5Dopen2(loc, name, H5P_DEFAULT);
  if (d < 0) return 0;
  hid_t   sp = H5Dget_space(d), t = H5Dget_type(d);
  hsize_t dims[2] = {0, 1};
  int     r       = H5Sget_simple_extent_ndims(sp);
  H5Sget_simple_extent_dims(sp, dims, NULL);
  if (!std::strcmp(name, "coordinates")) e->N = (PetscInt64)dims[0];
  else {
    RiftIOType type = H5Tget_class(t) == H5T_FLOAT ? RIFT_IO_REAL : (H5Tget_size(t) == 8 && sizeof(PetscInt) != 8 ? RIFT_IO_INT64 : RIFT_IO_INT);
    if (!std::strcmp(name, "gid")) type = RIFT_IO_INT64;
    e->fields.push_back(FieldInfo{name, r == 2 ? (PetscInt)dims[1] : 1, type});
  }
  H5Tclose(t);
  H5Sclose(sp);
  H5Dclose(d);
  return 0;
}
} // namespace

/* A restarted run continues the series at file index: the index keeps the earlier files that
   still exist (read back from their own attributes), so ParaView sees one series. */
PetscErrorCode RiftIOSeriesSetIndex(RiftIOSeries s, int index)
{
  PetscFunctionBegin;
  s->index = index;
  s->entries.clear();
  if (s->rank) PetscFunctionReturn(0);
  H5E_auto2_t efunc;
  void       *edata;
  H5Eget_auto2(H5E_DEFAULT, &efunc, &edata);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  for (int k = 0; k < index; k++) {
    char name[PETSC_MAX_PATH_LEN];
    std::snprintf(name, sizeof(name), "%s_%05d.h5", s->basename.c_str(), k);
    const std::string path = s->dir + "/" + name;
    if (access(path.c_str(), R_OK)) continue;
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) continue;
    Entry   e;
    double  t  = 0;
    int64_t st = 0;
    hid_t   a  = H5Aopen(f, "time", H5P_DEFAULT);
    if (a >= 0) H5Aread(a, H5T_NATIVE_DOUBLE, &t), H5Aclose(a);
    a = H5Aopen(f, "step", H5P_DEFAULT);
    if (a >= 0) H5Aread(a, H5T_NATIVE_INT64, &st), H5Aclose(a);
    e.file = name;
    e.time = t;
    e.step = st;
    e.N    = 0;
    H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, NULL, CollectField, &e);
    H5Fclose(f);
    s->entries.push_back(e);
    s->lastfile = path;
  }
  H5Eset_auto2(H5E_DEFAULT, efunc, edata);
  PetscFunctionReturn(0);
}

PetscErrorCode RiftIOSeriesDestroy(RiftIOSeries *s)
{
  PetscFunctionBegin;
  if (!s || !*s) PetscFunctionReturn(0);
  PetscCall(PetscCommDestroy(&(*s)->comm));
  delete *s;
  *s = NULL;
  PetscFunctionReturn(0);
}
