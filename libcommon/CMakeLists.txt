# libcommon: one static library; each folder is one namespace (docs/ARCHITECTURE.md).
set(RIBKIT_LAYERS base app math rib state image geom shading reyes)
set(sources)
foreach(layer IN LISTS RIBKIT_LAYERS)
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND sources ${layer_sources})
endforeach()

# The standard shaders' source, embedded (shading/front/standard_shaders.h).
file(GLOB standard_shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.sl)
set(standard_shaders_cpp ${CMAKE_CURRENT_BINARY_DIR}/standard_shaders.cpp)
add_custom_command(OUTPUT ${standard_shaders_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${standard_shaders_cpp} "-DSOURCES=${standard_shader_files}"
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${standard_shader_files} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding the standard shaders"
  VERBATIM)
list(APPEND sources ${standard_shaders_cpp})

add_library(common STATIC ${sources})
target_include_directories(common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(common PRIVATE ${RIBKIT_WARNINGS})
target_link_libraries(common PUBLIC ZLIB::ZLIB PkgConfig::OIIO Imath::Imath Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(common PUBLIC CLI11::CLI11)
endif()

# view/: the X11 image window of imgview (Xlib from Debian's libx11-dev), a library of its own so
# that no other tool links libX11. Without X11 imgview shows the terminal preview only.
find_package(X11)
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
if(NOT X11_FOUND)
  list(FILTER view_sources EXCLUDE REGEX "/window\\.cpp$")
endif()
add_library(common_view STATIC ${view_sources})
target_link_libraries(common_view PUBLIC common)
target_compile_options(common_view PRIVATE ${RIBKIT_WARNINGS})
if(X11_FOUND)
  target_link_libraries(common_view PRIVATE X11::X11)
  target_compile_definitions(common_view PUBLIC RIBKIT_HAVE_X11=1)
endif()
