# Helpers shared by the tool and test folders.

# add_tool(NAME SOURCES...): a thin main in tools/NAME linked against libcommon,
# written to build/bin/NAME. Tools that read or write images through OpenImageIO also link
# common_image_io (tools/CMakeLists.txt); render loads it as ribkit_image.so instead.
function(add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE common)
  target_compile_options(${name} PRIVATE ${RIBKIT_WARNINGS})
endfunction()

# add_unit_tests(AREA): one GoogleTest program per folder of tests/unit.
function(add_unit_tests area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(unit_${area} ${sources})
  target_link_libraries(unit_${area} PRIVATE common_image_io common GTest::gtest GTest::gtest_main)
  target_compile_options(unit_${area} PRIVATE ${RIBKIT_WARNINGS})
  target_compile_definitions(unit_${area} PRIVATE
    RIBKIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RIBKIT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    RIBKIT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(unit_${area} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
