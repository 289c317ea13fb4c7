# Test corpus: the meshes shipped in CGAL's data archive (Debian package
# libcgal-demo, /usr/share/doc/libcgal-dev/data.tar.gz). Only data/meshes/ is
# extracted, once, at configure time, into ${CMAKE_BINARY_DIR}/cgal-data.
#
#   INTRINSIC_CGAL_DATA_ARCHIVE   the archive (cache variable)
#   INTRINSIC_CGAL_MESHES_DIR     directory of the meshes (cache variable); when
#                                 set by the user to another place, nothing is
#                                 extracted and that directory is used as is.
#   INTRINSIC_CGAL_MESHES_FOUND   TRUE when the directory exists after this step

set(INTRINSIC_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "CGAL data archive (Debian package libcgal-demo)")
set(_intrinsic_cgal_data_root "${CMAKE_BINARY_DIR}/cgal-data")
set(_intrinsic_default_meshes_dir "${_intrinsic_cgal_data_root}/data/meshes")
set(INTRINSIC_CGAL_MESHES_DIR "${_intrinsic_default_meshes_dir}"
  CACHE PATH "Directory of the CGAL data meshes used by the corpus tests")

set(_intrinsic_stamp "${_intrinsic_cgal_data_root}/.extracted")
if(INTRINSIC_CGAL_MESHES_DIR STREQUAL _intrinsic_default_meshes_dir
   AND NOT EXISTS "${_intrinsic_stamp}")
  if(EXISTS "${INTRINSIC_CGAL_DATA_ARCHIVE}")
    message(STATUS "Extracting CGAL data meshes into ${_intrinsic_cgal_data_root}")
    file(REMOVE_RECURSE "${_intrinsic_cgal_data_root}")
    file(ARCHIVE_EXTRACT
      INPUT "${INTRINSIC_CGAL_DATA_ARCHIVE}"
      DESTINATION "${_intrinsic_cgal_data_root}"
      PATTERNS "data/meshes/*")
    file(WRITE "${_intrinsic_stamp}" "${INTRINSIC_CGAL_DATA_ARCHIVE}\n")
  else()
    message(STATUS "CGAL data archive not found (${INTRINSIC_CGAL_DATA_ARCHIVE}); "
      "install libcgal-demo to enable the corpus tests")
  endif()
endif()

if(IS_DIRECTORY "${INTRINSIC_CGAL_MESHES_DIR}")
  set(INTRINSIC_CGAL_MESHES_FOUND TRUE)
else()
  set(INTRINSIC_CGAL_MESHES_FOUND FALSE)
endif()
