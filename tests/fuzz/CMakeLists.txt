# libFuzzer target for the RIB lexer + parser (configured by `scripts/setup --fuzz`, which sets
# RIBKIT_FUZZ=ON and clang++). See README.md here for the run command.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RIBKIT_FUZZ needs clang++ (libFuzzer); tests/fuzz is skipped")
  return()
endif()

set(RIBKIT_FUZZ_SANITIZE address,undefined)
# The library is instrumented for coverage and the sanitizers too, so the fuzzer sees into the
# lexer and parser; every program linking `common` in this build then needs the sanitizer
# runtimes, hence the INTERFACE link option.
target_compile_options(common PRIVATE -fsanitize=fuzzer-no-link,${RIBKIT_FUZZ_SANITIZE}
                                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
target_link_options(common INTERFACE -fsanitize=${RIBKIT_FUZZ_SANITIZE})

add_executable(fuzz_rib_parser rib_parser_fuzz.cpp)
target_link_libraries(fuzz_rib_parser PRIVATE common)
target_compile_options(fuzz_rib_parser PRIVATE ${RIBKIT_WARNINGS}
                       -fsanitize=fuzzer,${RIBKIT_FUZZ_SANITIZE} -fno-omit-frame-pointer
                       -fno-sanitize-recover=undefined)
target_link_options(fuzz_rib_parser PRIVATE -fsanitize=fuzzer,${RIBKIT_FUZZ_SANITIZE})
