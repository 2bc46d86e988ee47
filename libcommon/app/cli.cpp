#include "app/cli.h"

#include <malloc.h>

#include <iostream>

#include "base/stream.h"

namespace app {

void tune_allocator() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

int run(CLI::App& cli, int argc, char** argv, const std::function<int()>& body) {
  tune_allocator();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::cout << cli.help();
    return kOk;
  } catch (const CLI::CallForAllHelp& e) {
    std::cout << cli.help("", CLI::AppFormatMode::All);
    return kOk;
  } catch (const CLI::Success&) {
    return kOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << cli.get_name() << ": " << e.what() << "\n"
              << "Run with --help for more information.\n";
    return kUsage;
  }
  try {
    return body();
  } catch (const base::StreamError& e) {
    std::cerr << cli.get_name() << ": " << e.what() << '\n';
  } catch (const std::bad_alloc&) {
    std::cerr << cli.get_name() << ": out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << cli.get_name() << ": " << e.what() << '\n';
  }
  return kDataError;
}

}  // namespace app
