#pragma once
// Files that ship with the project (built-in scenarios, the place-recognition vocabulary), found from the
// working directory or, when the program runs elsewhere, beside the program's source tree
// (build/bin/mvp_slam -> the checkout it was built from).
#include <string>

namespace mvp {

// `path` itself when it is absolute or exists from the working directory; else the same relative path
// under the source tree of the running program when it exists there; else `path` unchanged (the caller's
// open then reports it missing).
std::string findProjectFile(const std::string& path);

}  // namespace mvp
