// bench_make_rib [DIR]: makes the benchmark inputs in DIR (default: $RIBKIT_BENCH_DATA or
// build/bench-data) unless they exist, and prints their paths and sizes.
#include <exception>
#include <iostream>

#include "bench_data.h"

int main(int argc, char** argv) {
  try {
    std::string dir = argc > 1 ? argv[1] : bench::data_dir();
    bench::DataFiles files = bench::ensure_data(dir);
    for (const std::string* path : {&files.ascii, &files.binary, &files.ascii_gz, &files.binary_gz})
      std::cout << *path << " " << bench::file_size(*path) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "bench_make_rib: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
