// SPDX-License-Identifier: GPL-3.0-or-later
// InstallLayout: where the running program's own files are, relative to its executable, so that
// an install to any prefix (and the build tree, which has the same layout) finds them.
#pragma once

#include <string>

namespace gaitsym {

// The folder of the running executable (/proc/self/exe), or the working folder when that
// cannot be read.
std::string executableFolder();

// A file of the program's data folder (${CMAKE_INSTALL_DATADIR}/gaitsym beside bin/), e.g.
// dataFilePath("examples/walker/hopper.xml").
std::string dataFilePath(const std::string &relativePath);

} // namespace gaitsym
