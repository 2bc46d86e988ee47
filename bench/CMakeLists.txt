# Benchmarks (Google Benchmark): parse speed on a generated ~100 MB RIB and its binary and gzip
# twins. The data is generated under build/bench-data on first use (never in the source tree).
set(RIBKIT_BENCH_DATA_DIR ${CMAKE_BINARY_DIR}/bench-data)

add_library(bench_data STATIC bench_data.cpp)
target_link_libraries(bench_data PUBLIC common)
target_compile_options(bench_data PRIVATE ${RIBKIT_WARNINGS})
target_compile_definitions(bench_data PUBLIC RIBKIT_BENCH_DATA_DIR="${RIBKIT_BENCH_DATA_DIR}")

add_executable(bench_parse bench_parse.cpp)
target_link_libraries(bench_parse PRIVATE bench_data common benchmark::benchmark)
target_compile_options(bench_parse PRIVATE ${RIBKIT_WARNINGS})

# bench_make_rib [DIR]: writes the data files (if missing) and prints their paths.
add_executable(bench_make_rib bench_make_rib.cpp)
target_link_libraries(bench_make_rib PRIVATE bench_data common)
target_compile_options(bench_make_rib PRIVATE ${RIBKIT_WARNINGS})

# bench_maps: texture() and shadow() lookups per second (maps baked under build/bench-data).
add_executable(bench_maps bench_maps.cpp)
target_link_libraries(bench_maps PRIVATE common_image_io common benchmark::benchmark)
target_compile_options(bench_maps PRIVATE ${RIBKIT_WARNINGS})
target_compile_definitions(bench_maps PRIVATE RIBKIT_BENCH_DATA_DIR="${RIBKIT_BENCH_DATA_DIR}")

# bench_shading: the shading interpreter (plastic, 2 distant lights, 32×32 grid) against the
# same formula in C++.
add_executable(bench_shading bench_shading.cpp)
target_link_libraries(bench_shading PRIVATE common benchmark::benchmark)
target_compile_options(bench_shading PRIVATE ${RIBKIT_WARNINGS})

# bench_dice: geometry dicing speed (libcommon/geom).
add_executable(bench_dice bench_dice.cpp)
target_link_libraries(bench_dice PRIVATE common benchmark::benchmark)
target_compile_options(bench_dice PRIVATE ${RIBKIT_WARNINGS})
target_compile_definitions(bench_dice PRIVATE RIBKIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# bench_hider: the reyes back end (bucketing, sampling, compositing, filtering) on synthetic grids.
add_executable(bench_hider bench_hider.cpp)
target_link_libraries(bench_hider PRIVATE common_image_io common benchmark::benchmark)
target_compile_options(bench_hider PRIVATE ${RIBKIT_WARNINGS})
