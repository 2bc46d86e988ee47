// Shared scaffolding of the tools: exit codes and a CLI11 runner. Used only by tools/.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace app {

// Every tool: 0 ok, 1 data error (or images differ), 2 usage error.
enum ExitCode : int { kOk = 0, kDataError = 1, kUsage = 2 };

// Keeps freed memory in the process rather than handing it back to the kernel at once (glibc
// mallopt): the tools parse one large-array request after another, and fresh pages for each
// cost page faults. Called by run(); benchmarks call it to measure what the tools do.
void tune_allocator();

// Parses the command line (printing --help, or a usage error with exit 2) and runs `body`.
// A base::StreamError or other exception escaping `body` is printed as "tool: message" and gives
// exit 1, so no tool ends with an uncaught exception.
int run(CLI::App& cli, int argc, char** argv, const std::function<int()>& body);

}  // namespace app
