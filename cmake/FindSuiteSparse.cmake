# FindSuiteSparse: UMFPACK and KLU (and their AMD/COLAMD/BTF/config dependencies) from Debian's
# libsuitesparse-dev.
# Debian 12 ships SuiteSparse 5.12 without CMake package files, so the headers are found under
# /usr/include/suitesparse and the libraries with find_library. Defines the imported target
#   SuiteSparse::UMFPACK, SuiteSparse::KLU
# and SuiteSparse_FOUND.

find_path(SuiteSparse_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_UMFPACK_LIBRARY umfpack)
find_library(SuiteSparse_AMD_LIBRARY amd)
find_library(SuiteSparse_COLAMD_LIBRARY colamd)
find_library(SuiteSparse_CONFIG_LIBRARY suitesparseconfig)
find_library(SuiteSparse_KLU_LIBRARY klu)
find_library(SuiteSparse_BTF_LIBRARY btf)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_UMFPACK_LIBRARY SuiteSparse_KLU_LIBRARY
                SuiteSparse_BTF_LIBRARY SuiteSparse_AMD_LIBRARY
                SuiteSparse_COLAMD_LIBRARY SuiteSparse_CONFIG_LIBRARY)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::UMFPACK)
  add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED GLOBAL)
  set_target_properties(SuiteSparse::UMFPACK PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_UMFPACK_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES
      "${SuiteSparse_AMD_LIBRARY};${SuiteSparse_COLAMD_LIBRARY};${SuiteSparse_CONFIG_LIBRARY}")
endif()
# KLU (the direct solver's default backend): SuiteSparse::KLU.
if(SuiteSparse_FOUND AND SuiteSparse_KLU_LIBRARY AND SuiteSparse_BTF_LIBRARY
   AND NOT TARGET SuiteSparse::KLU)
  add_library(SuiteSparse::KLU UNKNOWN IMPORTED GLOBAL)
  set_target_properties(SuiteSparse::KLU PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_KLU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES
      "${SuiteSparse_BTF_LIBRARY};${SuiteSparse_AMD_LIBRARY};${SuiteSparse_COLAMD_LIBRARY};${SuiteSparse_CONFIG_LIBRARY}")
endif()
mark_as_advanced(SuiteSparse_KLU_LIBRARY SuiteSparse_BTF_LIBRARY)
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_UMFPACK_LIBRARY SuiteSparse_AMD_LIBRARY
                 SuiteSparse_COLAMD_LIBRARY SuiteSparse_CONFIG_LIBRARY)
