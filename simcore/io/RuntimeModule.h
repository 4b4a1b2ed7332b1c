// SPDX-License-Identifier: GPL-3.0-or-later
// RuntimeModule: the run-time modules (libgaitsym-mesh.so, libgaitsym-render.so) that a plain run
// does not load. They are found relative to the running executable, in the modules' folder of the
// install (${CMAKE_INSTALL_LIBDIR}/gaitsym beside bin/) or at the same relative place in the build
// tree, so no path of the build or source tree is compiled in.
#pragma once

#include <string>

namespace gaitsym {

// Where a module of this name is looked for.
std::string runtimeModulePath(const std::string &fileName);

// Loads the module (once; it stays loaded) and returns the address of `symbol`, or null with a
// message naming the file looked for and why it could not be used ("the module PATH could not be
// loaded (...)").
void *loadModuleSymbol(const std::string &fileName, const char *symbol, std::string &error);

} // namespace gaitsym
