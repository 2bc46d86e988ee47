# One folder per tool; a tool that does not exist yet has no folder.
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS tool_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/main.cpp)
    get_filename_component(name ${dir} NAME)
    add_tool(${name} ${dir}/main.cpp)
  endif()
endforeach()

# ribfilter --deps must not list the renderer's built-in shaders as files; it links no renderer
# code, so it is told their names (shaders/*.sl) at build time.
if(TARGET ribfilter)
  file(GLOB builtin_shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.sl)
  set(builtin_shader_names)
  foreach(f IN LISTS builtin_shader_files)
    get_filename_component(n ${f} NAME_WE)
    string(APPEND builtin_shader_names "${n},")
  endforeach()
  target_compile_definitions(ribfilter PRIVATE RIBKIT_BUILTIN_SHADERS="${builtin_shader_names}")
endif()

# imgview's window (libcommon/view/) is linked by imgview alone.
if(TARGET imgview)
  target_link_libraries(imgview PRIVATE common_view)
endif()

# OpenImageIO: linked by the tools that use it outright; render has no DT_NEEDED on it and loads
# the module ribkit_image.so in the background (libcommon/image/module.h), so it must be built.
foreach(tool IN ITEMS txmake imgview)
  if(TARGET ${tool})
    target_link_libraries(${tool} PRIVATE common_image_io)
  endif()
endforeach()
if(TARGET render)
  add_dependencies(render ribkit_image)
  # jemalloc's malloc and free take the place of glibc's for render and every library it
  # loads (its symbols come first in the global scope). render calls none of its functions by
  # name, so it is kept on the link line however the toolchain treats unused libraries.
  if(RIBKIT_JEMALLOC)
    target_link_libraries(render PRIVATE -Wl,--push-state,--no-as-needed PkgConfig::JEMALLOC
                                         -Wl,--pop-state)
  endif()
endif()
