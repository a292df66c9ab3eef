# `cmake --install`: the libraries, the public headers (include layout as in
# the source tree), the rrrt program and a CMake package (rrrtConfig.cmake,
# its version file and the exported targets rrrt::geometry, rrrt::datasets,
# rrrt::planning, rrrt::ompl, rrrt::render).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RRRT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rrrt)
set(rrrt_exported geometry datasets planning ompl render)
foreach(name ${rrrt_exported})
  set_target_properties(rrrt_${name} PROPERTIES EXPORT_NAME ${name})
endforeach()
list(TRANSFORM rrrt_exported PREPEND rrrt_ OUTPUT_VARIABLE rrrt_exported_targets)

install(TARGETS ${rrrt_exported_targets} EXPORT rrrtTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rrrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Public headers only: the quarantined backends (CGAL, FCL, Bullet, assimp, OSMesa)
# keep their headers private, so installed headers include only the
# standard library, Eigen and (planning/ompl/) OMPL.
install(DIRECTORY geometry datasets planning render
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h"
  PATTERN "cgal" EXCLUDE PATTERN "fcl" EXCLUDE PATTERN "bullet" EXCLUDE PATTERN "assimp" EXCLUDE PATTERN "osmesa" EXCLUDE PATTERN "ffmpeg" EXCLUDE
  PATTERN "module_path.h" EXCLUDE PATTERN "backend_module.h" EXCLUDE)

install(EXPORT rrrtTargets NAMESPACE rrrt:: DESTINATION ${RRRT_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/rrrtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rrrtConfig.cmake
  INSTALL_DESTINATION ${RRRT_INSTALL_CMAKEDIR})
# 0.x: a minor release may break the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rrrtConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rrrtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rrrtConfigVersion.cmake
  DESTINATION ${RRRT_INSTALL_CMAKEDIR})
