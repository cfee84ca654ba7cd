# The host side's layers, lowest first; every #include points down or sideways:
#   core/                        fixel/...
#   boards/<transport>/          core + the other transports and board descriptions
#   host_sim/devsim/             core (device simulators)
#   host_sim/model/              core (scene model: scenes, meshes, view, lights, conversion)
#   host_sim/reference/          core + model (the double reference)
#   host_sim/src/                core + model + reference (the fixed path, images, commands)
#   host_sim/show/, host_sim/cli/, host_sim/bake/  anything above: the composition programs
# Run with cmake -DSRC=<source dir> [-DHOST_LINKS="<fixel_host's link closure>"] -P check-layers.cmake.
# A quoted include's first path component names the folder it comes from; a bare
# name ("x.hpp") is the including file's own folder or a generated header.
if(NOT SRC)
  message(FATAL_ERROR "check-layers: -DSRC=<source dir> is required")
endif()

# The transports and board descriptions under boards/ (a new one is added here; a program that
# puts boards together with host_sim goes to host_sim/show/ instead).
set(_boards "common,usb,ft232h,gud,spidev-gpiod,fbdev,lm3s6965evb,mps2,versatilepb")
# <folder under SRC>|<allowed include roots, comma-separated>
set(_layers
  "core|fixel"
  "boards|fixel,${_boards}"
  "host_sim/devsim|fixel,devsim"
  "host_sim/model|fixel,model"
  "host_sim/reference|fixel,model,reference"
  "host_sim/src|fixel,model,reference,src")

set(_bad "")
set(_files 0)
foreach(layer IN LISTS _layers)
  string(REGEX REPLACE "\\|.*" "" _dir "${layer}")
  string(REGEX REPLACE ".*\\|" "" _allowed "${layer}")
  set(_allowed_text "${_allowed}")
  string(REPLACE "," ";" _allowed "${_allowed}")
  if(NOT IS_DIRECTORY ${SRC}/${_dir})
    list(APPEND _bad "${_dir}/: missing folder")
    continue()
  endif()
  file(GLOB_RECURSE _srcs ${SRC}/${_dir}/*.hpp ${SRC}/${_dir}/*.cpp ${SRC}/${_dir}/*.h)
  foreach(f IN LISTS _srcs)
    math(EXPR _files "${_files} + 1")
    file(STRINGS ${f} _incs REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    file(RELATIVE_PATH _rel ${SRC} ${f})
    foreach(inc IN LISTS _incs)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" _path "${inc}")
      if(NOT _path MATCHES "/")
        continue()
      endif()
      string(REGEX REPLACE "/.*" "" _root "${_path}")
      list(FIND _allowed ${_root} _at)
      if(_at LESS 0)
        list(APPEND _bad "${_rel}: #include \"${_path}\" (${_dir}/ may include only: ${_allowed_text})")
      endif()
    endforeach()
  endforeach()
endforeach()

# The simulator's library must not carry the hardware transports' system libraries.
if(DEFINED HOST_LINKS)
  foreach(lib IN LISTS HOST_LINKS)
    if(lib MATCHES "LIBUSB|GPIOD|usb-1|gpiod|fixel_board_")
      list(APPEND _bad "fixel_host links ${lib} (transports belong to fixel-show / fixel-sim only)")
    endif()
  endforeach()
endif()

if(_files EQUAL 0)
  message(FATAL_ERROR "check-layers: no source file found under ${SRC}")
endif()
if(_bad)
  list(JOIN _bad "\n  " _msg)
  message(FATAL_ERROR "check-layers: an include or link runs from a lower layer to a higher one:\n  ${_msg}")
endif()
message(STATUS "check-layers: ${_files} files, every include points down")
