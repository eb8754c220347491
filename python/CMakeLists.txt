# The Python package (docs/python.md): the _core extension, linked with the library, and the
# package's Python files beside it in the build tree, so that PYTHONPATH=<build>/python imports
# it; `cmake --install` puts both where Debian's python3 looks (and so does the Debian package).
# NO_EXTRAS: no link-time optimisation (its serial LTRANS warning on every build, and minutes).
pybind11_add_module(cagecheck_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(cagecheck_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/cagecheck)
target_compile_options(cagecheck_python PRIVATE -Wall -Wextra)
target_link_libraries(cagecheck_python PRIVATE cagecheck::cagecheck)

set(CAGECHECK_PYTHON_FILES __init__.py _scene.py _results.py dask.py _dask_client.py _dask_region.py)
foreach(f ${CAGECHECK_PYTHON_FILES})
  configure_file(cagecheck/${f} ${PROJECT_BINARY_DIR}/python/cagecheck/${f} COPYONLY)
endforeach()

# Debian's python3 reads /usr/lib/python3/dist-packages, and /usr/local/lib/python3.X/dist-packages
# (any other prefix: the same relative path, put on PYTHONPATH). Chosen when installing, from the
# prefix then in force: cpack installs into <staging>/usr while the build's own prefix may be
# another, so a prefix ending in /usr counts as /usr.
set(CAGECHECK_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where the Python package is installed, relative to the prefix (empty: as Debian's python3 reads)")
list(TRANSFORM CAGECHECK_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cagecheck/)
list(JOIN CAGECHECK_PYTHON_FILES "\" \"" python_files)
install(CODE "
  set(site \"${CAGECHECK_PYTHON_INSTALL_DIR}\")
  if(NOT site AND \"\${CMAKE_INSTALL_PREFIX}\" MATCHES \"(^|/)usr/?$\")
    set(site lib/python3/dist-packages)
  elseif(NOT site)
    set(site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${site}/cagecheck\" TYPE FILE
       FILES \"${python_files}\" \"$<TARGET_FILE:cagecheck_python>\")
")
