// SPDX-License-Identifier: GPL-3.0-or-later
// OutputPaths: the rule for files a model file names for writing (GLOBAL OutputModelStateFilename
// and OutputKinematicsFile): they must stay inside the run's output folder, so that a shared
// model cannot write over a user's other files.
#pragma once

#include <string>

namespace gaitsym {

// Empty when `path`, as a model file gives it, names a file inside `folder` (empty: the working
// folder) once `..` and the symbolic links of existing folders and files are resolved; otherwise
// a phrase saying why not ("is an absolute path", "leaves the output folder through ..", "leads
// out of the output folder through a symbolic link, to /x/y").
std::string pathLeavesFolder(const std::string &path, const std::string &folder);

// The absolute, resolved form of `folder` (empty: the working folder), as messages show it.
std::string resolvedFolder(const std::string &folder);

// The command-line option that lets a model name files outside the output folder.
inline constexpr const char *kAllowModelPathsOption = "--allow-model-paths";

} // namespace gaitsym
