# Python bindings of the SFAE VTK modules, made by VTK's own wrapper tools (vtkWrapPython-9.1 from
# python3-vtk9). The package lands in <build>/lib/python3/site-packages/sfae: the wrapped
# modules sfae.SFAEFilters and sfae.SFAEWidgets, plus __init__.py (copied from python/sfae/)
# that imports their classes so `from sfae import vtkSFAEFaceSource` works next to `import vtk`
# from Debian's /usr/bin/python3.
# (find_package(VTK COMPONENTS Python WrappingPythonCore) is done by the top-level file.)
set(SFAE_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/site-packages")
set(SFAE_PYTHON_SITE_DIR "${CMAKE_BINARY_DIR}/${SFAE_PYTHON_SITE}" PARENT_SCOPE)
vtk_module_wrap_python(
  MODULES ${sfae_modules}
  TARGET SFAE::Python
  PYTHON_PACKAGE sfae
  MODULE_DESTINATION ${SFAE_PYTHON_SITE}
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)

# The package's pure-Python part, copied at build time so edits to python/sfae/*.py are picked up.
file(GLOB sfae_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sfae/*.py)
set(sfae_python_outputs)
foreach(f IN LISTS sfae_python_files)
  get_filename_component(name ${f} NAME)
  set(out "${CMAKE_BINARY_DIR}/${SFAE_PYTHON_SITE}/sfae/${name}")
  add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${out}
    DEPENDS ${f} COMMENT "Copying sfae/${name}")
  list(APPEND sfae_python_outputs ${out})
endforeach()
add_custom_target(sfae_python_package ALL DEPENDS ${sfae_python_outputs})
install(FILES ${sfae_python_files} DESTINATION ${SFAE_PYTHON_SITE}/sfae)
