# cpack -G DEB: a Debian package of what `cmake --install` installs (the
# program, the OSMesa module, the plot script, headers, libraries, the CMake
# package and the Python module) under /usr. Depends: the Debian runtime
# libraries the binaries link, as dpkg-shlibdeps finds them, and what the
# Python module and the plots import.
set(CPACK_PACKAGE_NAME rrrt)
set(CPACK_PACKAGE_VENDOR "rrrt developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "retraction-based RRT planning on exact geometry")
set(CPACK_PACKAGE_DESCRIPTION "rrrt plans 6-DOF rigid-body motions through narrow passages with the retraction-based RRT of Zhang and Manocha (ICRA 2008) on exact collision and contact queries (CGAL), and certifies every returned path.")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)  # the install code sees the prefix /usr (apps/python/CMakeLists.txt)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "rrrt developers <rrrt@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(RRRT_WITH_PYTHON)
  # The module is built for one CPython version (its ABI tag).
  math(EXPR rrrt_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${rrrt_next_minor}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libcgal-dev, libeigen3-dev, libompl-dev")
include(CPack)
