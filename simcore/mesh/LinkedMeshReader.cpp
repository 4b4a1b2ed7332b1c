// SPDX-License-Identifier: GPL-3.0-or-later
// LinkedMeshReader: installs assimp's mesh reader at start-up in the programs that link it in
// (the desktop application, the tests, the fuzzers and the benchmarks), so that they need no
// run-time module.
#include "MeshReader.h"

namespace {

struct InstallAssimpReader {
    InstallAssimpReader() { gaitsym::setMeshReader(&gaitsym::readMeshWithAssimp); }
} installAssimpReader;

} // namespace
