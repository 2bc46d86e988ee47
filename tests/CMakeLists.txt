include(GoogleTest)
file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(area IN LISTS areas)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area})
    add_unit_tests(${area})
  endif()
endforeach()

# unit_image_module loads the module render loads (build/lib/ribkit_image.so).
if(TARGET unit_image_module)
  add_dependencies(unit_image_module ribkit_image)
endif()

# Layering: a folder of libcommon includes only folders to its left.
add_test(NAME layering COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-layering ${CMAKE_SOURCE_DIR}/libcommon)

file(GLOB tool_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.sh)
foreach(script IN LISTS tool_tests)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME tools.${name} COMMAND bash ${script} ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
endforeach()

# Golden suites (tests/golden/<suite>/<case>/), each with its own CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/golden/CMakeLists.txt)
  add_subdirectory(golden)
endif()

# Stability suite (tests/stability/): scenes that break naive renderers, each with assertions;
# registered as stability.* so scripts/test runs them.
add_executable(stability_tests ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability_test.cpp)
target_link_libraries(stability_tests PRIVATE common_image_io common GTest::gtest GTest::gtest_main)
target_compile_options(stability_tests PRIVATE ${RIBKIT_WARNINGS})
target_compile_definitions(stability_tests PRIVATE
  RIBKIT_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability")
gtest_discover_tests(stability_tests TEST_PREFIX "stability." DISCOVERY_TIMEOUT 60)

# The viewer's unit tests link its library; x11probe (screenshots, synthetic key and mouse events)
# is what tests/tools/imgview_x11.sh looks at imgview's window with.
if(TARGET unit_view)
  target_link_libraries(unit_view PRIVATE common_view)
endif()
find_package(X11 QUIET)
if(X11_FOUND)
  add_executable(x11probe tools/x11probe.cpp)
  target_link_libraries(x11probe PRIVATE X11::X11)
  target_compile_options(x11probe PRIVATE ${RIBKIT_WARNINGS})
endif()
