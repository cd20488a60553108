# rift.mk -- build make-based PETSc applications against Rift.
#
# Use it the way PETSc's own makefiles are used:
#
#   RIFT_DIR = /path/to/rift/prefix                  # an installed Rift (cmake --install)
#   include $(RIFT_DIR)/share/rift/makefiles/rift.mk
#
# or, for an uninstalled build tree:
#
#   RIFT_DIR       = /path/to/rift/source
#   RIFT_BUILD_DIR = /path/to/rift/build             # where librift.so was built
#   include $(RIFT_DIR)/makefiles/rift.mk
#
# then `make ex` builds ex from ex.cxx with the pattern rule below, or write your own rules with
#
#   $(RIFT_INCLUDE)   -I flags: Rift, PETSc (and MPI when CXX is not an MPI wrapper)
#   $(RIFT_CXXFLAGS)  -std=c++17 plus $(RIFT_INCLUDE) and PETSc's preprocessor flags
#   $(RIFT_LIB)       -L/-rpath/-l flags: Rift, PETSc (and MPI when CXX is not an MPI wrapper)
#
# PETSc is found with pkg-config (`pkg-config --cflags --libs PETSc`); set PKG_CONFIG_PATH if
# PETSc.pc is not in pkg-config's default path.  The compiler defaults to mpicxx, which adds the
# MPI flags itself; with any other CXX the MPI flags are taken from `pkg-config mpi-cxx` (or
# ompi-cxx, mpich) instead.  Your own CXXFLAGS, CPPFLAGS, LDFLAGS and LDLIBS are honoured.

ifeq ($(strip $(RIFT_DIR)),)
  $(error rift.mk: set RIFT_DIR to the Rift install prefix (or source tree, with RIFT_BUILD_DIR))
endif

# `CXX ?= mpicxx` would never apply: make predefines CXX (origin "default"), so test the origin.
ifeq ($(origin CXX),default)
  CXX = mpicxx
endif
PKG_CONFIG ?= pkg-config

ifneq ($(shell $(PKG_CONFIG) --exists PETSc && echo yes),yes)
  $(error rift.mk: `$(PKG_CONFIG) --exists PETSc` failed; add the folder of PETSc.pc to PKG_CONFIG_PATH)
endif
RIFT_PETSC_CFLAGS := $(shell $(PKG_CONFIG) --cflags PETSc)
RIFT_PETSC_LIBDIR := $(shell $(PKG_CONFIG) --variable=libdir PETSc)
RIFT_PETSC_LIBS   := $(shell $(PKG_CONFIG) --libs PETSc)
ifneq ($(strip $(RIFT_PETSC_LIBDIR)),)
  RIFT_PETSC_LIBS += -Wl,-rpath,$(RIFT_PETSC_LIBDIR)
endif

# MPI: nothing to add when the compiler is an MPI wrapper (mpicxx, mpic++, mpiCC, ...)
ifeq ($(findstring mpi,$(notdir $(firstword $(CXX)))),)
  RIFT_MPI_PC     := $(firstword $(foreach m,mpi-cxx ompi-cxx mpich,$(shell $(PKG_CONFIG) --exists $(m) && echo $(m))))
  RIFT_MPI_CFLAGS := $(if $(RIFT_MPI_PC),$(shell $(PKG_CONFIG) --cflags $(RIFT_MPI_PC)))
  RIFT_MPI_LIBS   := $(if $(RIFT_MPI_PC),$(shell $(PKG_CONFIG) --libs $(RIFT_MPI_PC)))
endif

# Rift itself: headers are in $(RIFT_DIR)/include in both layouts; the library is in the build
# tree, or in the install's libdir (lib, lib64 or lib/<multiarch>).  Override RIFT_LIBDIR if need be.
ifneq ($(strip $(RIFT_BUILD_DIR)),)
  RIFT_LIBDIR ?= $(RIFT_BUILD_DIR)
else
  RIFT_LIBDIR ?= $(patsubst %/,%,$(dir $(firstword $(wildcard \
                   $(RIFT_DIR)/lib/librift.so $(RIFT_DIR)/lib64/librift.so $(RIFT_DIR)/lib/*/librift.so))))
endif
ifeq ($(strip $(RIFT_LIBDIR)),)
  $(error rift.mk: no librift.so under $(RIFT_DIR)/lib*; is RIFT_DIR an installed prefix? (else set RIFT_BUILD_DIR))
endif

RIFT_INCLUDE  = -I$(RIFT_DIR)/include $(RIFT_PETSC_CFLAGS) $(RIFT_MPI_CFLAGS)
RIFT_CXXFLAGS = -std=c++17 $(RIFT_INCLUDE)
RIFT_LIB      = -L$(RIFT_LIBDIR) -Wl,-rpath,$(RIFT_LIBDIR) -lrift $(RIFT_PETSC_LIBS) $(RIFT_MPI_LIBS)

# `make ex` builds ex from ex.cxx; `make ex.o` compiles only.
%: %.cxx
	$(CXX) $(RIFT_CXXFLAGS) $(CPPFLAGS) $(CXXFLAGS) -o $@ $< $(LDFLAGS) $(RIFT_LIB) $(LDLIBS)
%.o: %.cxx
	$(CXX) $(RIFT_CXXFLAGS) $(CPPFLAGS) $(CXXFLAGS) -c -o $@ $<
