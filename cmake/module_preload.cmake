# cmake -DMODULE=<ribkit_image.so> -DOUT=<list> -DLDD=<ldd> -DREADELF=<readelf> -P module_preload.cmake
#
# Writes OUT: the shared libraries MODULE needs, directly or not, one absolute path a line, each
# after every library it needs itself (depth first over DT_NEEDED, as ldd resolves the names).
# image::ModuleBackend loads them in this order before the module (image/module.h says why).
# When ldd or readelf is missing or fails, OUT lists nothing and the module loads as it is.
cmake_minimum_required(VERSION 3.20)

set(header "# Loaded before ribkit_image.so, in this order (cmake/module_preload.cmake).\n")
file(WRITE "${OUT}.tmp" "${header}")

function(finish)
  file(RENAME "${OUT}.tmp" "${OUT}")
endfunction()

if(NOT LDD OR NOT READELF)
  finish()
  return()
endif()
execute_process(COMMAND "${LDD}" "${MODULE}" OUTPUT_VARIABLE ldd_out RESULT_VARIABLE ldd_rc
                ERROR_QUIET)
if(NOT ldd_rc EQUAL 0)
  finish()
  return()
endif()

# soname => path, for the names ldd resolved.
string(REPLACE "\n" ";" ldd_lines "${ldd_out}")
foreach(line IN LISTS ldd_lines)
  if(line MATCHES "^[ \t]*([^ \t]+) => (/[^ \t]+) \\(")
    set("path_of_${CMAKE_MATCH_1}" "${CMAKE_MATCH_2}")
  endif()
endforeach()

function(needed_of file result)
  execute_process(COMMAND "${READELF}" -d --wide "${file}" OUTPUT_VARIABLE out ERROR_QUIET)
  string(REGEX MATCHALL "\\(NEEDED\\)[^[\n]*\\[[^]\n]*\\]" entries "${out}")
  set(names)
  foreach(e IN LISTS entries)
    string(REGEX REPLACE ".*\\[([^]]*)\\]" "\\1" name "${e}")
    list(APPEND names "${name}")
  endforeach()
  set(${result} "${names}" PARENT_SCOPE)
endfunction()

# Post-order: a library is listed once all it needs is (a cycle is cut where it closes).
set_property(GLOBAL PROPERTY preload_seen "")
set_property(GLOBAL PROPERTY preload_order "")
function(visit file)
  get_property(seen GLOBAL PROPERTY preload_seen)
  if(file IN_LIST seen)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY preload_seen "${file}")
  needed_of("${file}" names)
  foreach(name IN LISTS names)
    if(DEFINED "path_of_${name}")
      visit("${path_of_${name}}")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY preload_order "${file}")
endfunction()

needed_of("${MODULE}" direct)
foreach(name IN LISTS direct)
  if(DEFINED "path_of_${name}")
    visit("${path_of_${name}}")
  endif()
endforeach()

get_property(order GLOBAL PROPERTY preload_order)
foreach(file IN LISTS order)
  file(APPEND "${OUT}.tmp" "${file}\n")
endforeach()
finish()
