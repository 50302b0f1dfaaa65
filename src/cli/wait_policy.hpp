// How drumdem's OpenMP threads wait (src/cli/wait_policy.cpp sets the
// default before libgomp starts).
#pragma once
#include <string>

namespace drumdem {

// The wait setting libgomp started with, in words (drumdem info prints it).
std::string omp_wait_description();

}  // namespace drumdem
