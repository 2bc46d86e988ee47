# One folder per tool; a tool that does not exist yet has no folder.
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS tool_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/main.cpp)
    get_filename_component(name ${dir} NAME)
    add_tool(${name} ${dir}/main.cpp)
  endif()
endforeach()
