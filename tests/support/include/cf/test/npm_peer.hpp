#pragma once
// Test-time peers written by others (npm packages, never linked into cinefleet), installed on demand.
#include <string>
#include <vector>

namespace cf::test {

// Installs the npm `packages` (exact versions, "name@1.2.3") into `dir` once: a lock file serialises the
// test processes that ask at the same time (ctest runs a suite's tests in parallel, and two npm installs
// into one folder leave a half-written package), and a marker written after a complete install tells
// later tests it is there. Returns why it could not (npm's output), or an empty string.
std::string install_npm_packages(const std::string& dir, const std::vector<std::string>& packages);

}  // namespace cf::test
