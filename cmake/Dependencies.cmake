# Every dependency comes from Debian 12; a missing one stops configure with the apt package to install.
include(FindPkgConfig)

macro(flowfold_require_package name package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "flowfold needs ${name}: install it with `apt-get install ${package}`")
  endif()
endmacro()

flowfold_require_package(Eigen3 libeigen3-dev NO_MODULE)
flowfold_require_package(OpenMesh libopenmesh-dev)
flowfold_require_package(CLI11 libcli11-dev)
flowfold_require_package(TinyGLTF libtinygltf-dev)
flowfold_require_package(nlohmann_json nlohmann-json3-dev)
if(FLOWFOLD_TESTS)
  flowfold_require_package(doctest doctest-dev)
endif()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "flowfold needs pkg-config: install it with `apt-get install pkg-config`")
endif()
macro(flowfold_require_pkgconfig target module package)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR "flowfold needs ${module}: install it with `apt-get install ${package}`")
  endif()
endmacro()
flowfold_require_pkgconfig(CAIRO cairo libcairo2-dev)
flowfold_require_pkgconfig(PANGOCAIRO pangocairo libpango1.0-dev)
# DXF for laser software, written through dxflib (the library LibreCAD and QCAD use), which gets the
# header, table and entity sections right for the readers we target.
flowfold_require_pkgconfig(DXFLIB dxflib libdxflib-dev)
# JPEG textures (most glTF and OBJ/MTL models use them), decoded by libjpeg-turbo: a well-kept decoder of
# untrusted files; Cairo reads only PNG.
flowfold_require_pkgconfig(LIBJPEG libjpeg libjpeg62-turbo-dev)
