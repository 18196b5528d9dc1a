#pragma once
// Files that ship with the project (built-in scenarios, the place-recognition vocabulary), found from the
// working directory or, when the program runs elsewhere, beside the program's source tree
// (build/bin/mvp_slam -> the checkout it was built from), or in the source tree it was built from
// (a build folder outside the checkout).
#include <string>

namespace mvp {

// `path` itself when it is absolute or exists from the working directory; else the same relative path
// two folders above the running program, or under the source folder the library was compiled from,
// when it exists there; else `path` unchanged (the caller's open then reports it missing).
std::string findProjectFile(const std::string& path);

}  // namespace mvp
