// SPDX-License-Identifier: GPL-3.0-or-later
// InstallLayout: the program's data folder, found relative to the executable.
#include "InstallLayout.h"

#include <filesystem>

#ifndef GAITSYM_DATA_DIR
#define GAITSYM_DATA_DIR "../share/gaitsym"
#endif

namespace gaitsym {

std::string executableFolder()
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    return (ec ? fs::current_path(ec) : executable.parent_path()).string();
}

std::string dataFilePath(const std::string &relativePath)
{
    const std::filesystem::path folder = executableFolder();
    return (folder / GAITSYM_DATA_DIR / relativePath).lexically_normal().string();
}

} // namespace gaitsym
