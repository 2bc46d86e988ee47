# libcommon: one static library; each folder is one namespace (docs/ARCHITECTURE.md).
# image/ is a library of its own, common_image (position-independent, since the shared object
# ribkit_image below holds it too), and image/oiio/ — the only code that includes OpenImageIO —
# is common_image_io: programs that link OpenImageIO (txmake, imgview, the tests) link it, render
# loads it at run time as ribkit_image.so (image/module.h).
set(RIBKIT_LAYERS base app math rib state geom shading reyes)
set(sources)
foreach(layer IN LISTS RIBKIT_LAYERS)
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND sources ${layer_sources})
endforeach()
file(GLOB image_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp)
file(GLOB image_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/*.cpp)
list(FILTER image_io_sources EXCLUDE REGEX "/module_entry\\.cpp$")

add_library(common_image STATIC ${image_sources})
set_target_properties(common_image PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(common_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(common_image PRIVATE ${RIBKIT_WARNINGS})
target_link_libraries(common_image PUBLIC Threads::Threads ${CMAKE_DL_LIBS})

add_library(common_image_io STATIC ${image_io_sources})
set_target_properties(common_image_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(common_image_io PRIVATE ${RIBKIT_WARNINGS})
target_link_libraries(common_image_io PUBLIC common_image PkgConfig::OIIO Imath::Imath)

# The module render loads: exports ribkit_image_backend alone, lands in build/lib (where
# image::module_path() looks, beside build/bin).
add_library(ribkit_image MODULE ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/module_entry.cpp)
set_target_properties(ribkit_image PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/lib)
target_compile_options(ribkit_image PRIVATE ${RIBKIT_WARNINGS})
target_link_libraries(ribkit_image PRIVATE common_image_io)
target_link_options(ribkit_image PRIVATE
  -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/ribkit_image.map -Wl,--no-undefined)
set_property(TARGET ribkit_image APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_SOURCE_DIR}/cmake/ribkit_image.map)
# Beside it, the order in which image::ModuleBackend loads its libraries first
# (image::preload_list_path), made from what ldd resolves for it.
find_program(RIBKIT_LDD ldd)
find_program(RIBKIT_READELF NAMES ${CMAKE_READELF} readelf)
add_custom_command(TARGET ribkit_image POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:ribkit_image>
          -DOUT=${CMAKE_BINARY_DIR}/lib/ribkit_image.preload -DLDD=${RIBKIT_LDD}
          -DREADELF=${RIBKIT_READELF} -P ${CMAKE_SOURCE_DIR}/cmake/module_preload.cmake
  COMMENT "Listing the libraries ribkit_image.so loads"
  VERBATIM)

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
# The per-point loops of the lighting functions, of normalize() and of the lights' unit L take
# square roots of sums of squares (never negative); with errno set by sqrt of a negative number
# each sqrt is a branch, and the loops do not vectorize. The library never reads errno, and sqrt is exact either way (same floats).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/shading/vm/lighting.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/shading/builtins/geometric.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/shading/vm/grid_runner.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(common PUBLIC common_image ZLIB::ZLIB Imath::Imath Threads::Threads)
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
