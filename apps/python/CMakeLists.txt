# The rrrt Python module (import rrrt), built with pybind11 for
# ${Python3_EXECUTABLE}: three binding files over the plain interfaces of
# rrrt_frontend and the libraries (no CGAL, FCL, OMPL or OSMesa header), so
# they compile in parallel and quickly. NO_EXTRAS: no LTO, which would
# recompile the static libraries at link time on 2 cores.
pybind11_add_module(rrrt_python MODULE NO_EXTRAS module.cpp queries.cpp tasks.cpp)
set_target_properties(rrrt_python PROPERTIES OUTPUT_NAME rrrt)
rrrt_target_defaults(rrrt_python)
target_link_libraries(rrrt_python PRIVATE rrrt_frontend)

# cmake --install: into PREFIX/lib/python3.X/dist-packages, which Debian's
# python3 has on its path for PREFIX /usr/local; for PREFIX /usr (the Debian
# package) into Debian's own lib/python3/dist-packages. Decided when
# installing, since `cmake --install --prefix` and CPack choose the prefix then.
set(RRRT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE PATH "Where cmake --install puts the rrrt module (relative to a prefix other than /usr)")
install(CODE "
  set(rrrt_python_dir \"${RRRT_PYTHON_INSTALL_DIR}\")
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(rrrt_python_dir lib/python3/dist-packages)
  endif()
  file(INSTALL \"$<TARGET_FILE:rrrt_python>\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${rrrt_python_dir}\")
")
