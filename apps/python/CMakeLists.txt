# The rrrt Python package (import rrrt), built with pybind11 for
# ${Python3_EXECUTABLE}: the compiled module rrrt._rrrt from three binding
# files over the plain interfaces of rrrt_frontend and the libraries (no
# CGAL, FCL, OMPL or OSMesa header), so they compile in parallel and
# quickly, and the package's pure files in rrrt/ (its __init__.py, the type
# stubs, py.typed). NO_EXTRAS: no LTO, which would recompile the static
# libraries at link time on 2 cores. The build tree holds the package as
# installed: build/apps/python/rrrt/.
set(RRRT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rrrt)
pybind11_add_module(rrrt_python MODULE NO_EXTRAS module.cpp queries.cpp tasks.cpp pictures.cpp)
set_target_properties(rrrt_python PROPERTIES OUTPUT_NAME _rrrt LIBRARY_OUTPUT_DIRECTORY ${RRRT_PYTHON_PACKAGE_DIR})
rrrt_target_defaults(rrrt_python)
target_link_libraries(rrrt_python PRIVATE rrrt_frontend)
set(rrrt_python_files __init__.py __init__.pyi py.typed)
foreach(file ${rrrt_python_files})
  configure_file(rrrt/${file} ${RRRT_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
list(TRANSFORM rrrt_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/rrrt/)

# cmake --install: into PREFIX/lib/python3.X/dist-packages/rrrt, which
# Debian's python3 has on its path for PREFIX /usr/local; for PREFIX /usr
# (the Debian package) into Debian's own lib/python3/dist-packages. Decided
# when installing, since `cmake --install --prefix` and CPack choose the
# prefix then.
set(RRRT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE PATH "Where cmake --install puts the rrrt package (relative to a prefix other than /usr)")
install(CODE "
  set(rrrt_python_dir \"${RRRT_PYTHON_INSTALL_DIR}\")
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(rrrt_python_dir lib/python3/dist-packages)
  endif()
  file(INSTALL \"$<TARGET_FILE:rrrt_python>\" ${rrrt_python_files}
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${rrrt_python_dir}/rrrt\")
")
